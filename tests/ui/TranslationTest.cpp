// The German and French translations are compiled in and reach the window's menus.
#include <QMenuBar>
#include <QTranslator>
#include <QtTest>

#include "MainWindow.h"

class TranslationTest : public QObject {
  Q_OBJECT
 private slots:
  void menusAreTranslated_data() {
    QTest::addColumn<QString>("locale");
    QTest::addColumn<QString>("fileMenu");
    QTest::newRow("German") << "de_DE" << "&Datei";
    QTest::newRow("French") << "fr_FR" << "&Fichier";
  }
  void menusAreTranslated() {
    QFETCH(QString, locale);
    QFETCH(QString, fileMenu);
    QTranslator translator;
    QVERIFY(translator.load(QLocale(locale), QStringLiteral("diaphane"), QStringLiteral("_"),
                            QStringLiteral(":/i18n")));
    QVERIFY(QCoreApplication::installTranslator(&translator));
    diaphane::ui::MainWindow window;
    QCOMPARE(window.menuBar()->actions().first()->text(), fileMenu);
    QCoreApplication::removeTranslator(&translator);
  }
};

QTEST_MAIN(TranslationTest)
#include "TranslationTest.moc"
