// The German, French and Spanish translations are compiled in, reach the window's menus, and
// leave no string of the user interface untranslated.
#include <QFile>
#include <QMenuBar>
#include <QTranslator>
#include <QtTest>

#include "ui/MainWindow.h"

class TranslationGLTest : public QObject {
  Q_OBJECT
 private slots:
  void menusAreTranslated_data() {
    QTest::addColumn<QString>("locale");
    QTest::addColumn<QString>("fileMenu");
    QTest::newRow("German") << "de_DE"
                            << "&Datei";
    QTest::newRow("French") << "fr_FR"
                            << "&Fichier";
    QTest::newRow("Spanish") << "es_ES"
                             << "&Archivo";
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

  void everyStringIsTranslated() {
    for (const QString& language :
         {QStringLiteral("de"), QStringLiteral("fr"), QStringLiteral("es")}) {
      QFile file(QStringLiteral(DIAPHANE_SOURCE_DIR "/translations/diaphane_%1.ts").arg(language));
      QVERIFY2(file.open(QIODevice::ReadOnly), qPrintable(file.fileName()));
      const QString text = QString::fromUtf8(file.readAll());
      QVERIFY2(!text.contains(QStringLiteral("type=\"unfinished\"")),
               qPrintable(file.fileName() + QStringLiteral(" has untranslated strings")));
      QVERIFY(text.count(QStringLiteral("<source>")) > 50);
    }
  }
};

QTEST_MAIN(TranslationGLTest)
#include "TranslationGLTest.moc"
