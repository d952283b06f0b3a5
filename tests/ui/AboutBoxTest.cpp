// Help > About names the version, every library with its version, the GL implementation, and
// says that Diaphane is not for diagnostic use.
#include <QtTest>

#include "ui/AboutBox.h"
#include "util/LibraryVersions.h"

class AboutBoxTest : public QObject {
  Q_OBJECT
 private slots:
  void namesVersionsAndTheIntendedUse() {
    const QString text = diaphane::ui::AboutBox::text(QStringLiteral("Mesa, llvmpipe, 4.5"));
    QVERIFY(text.contains(QStringLiteral(DIAPHANE_VERSION)));
    QVERIFY(text.contains(QStringLiteral("Not for diagnostic use")));
    QVERIFY(text.contains(QStringLiteral("Qt ") + QString::fromLatin1(qVersion())));
    QVERIFY(text.contains(QStringLiteral("llvmpipe")));
    const auto libraries = diaphane::libraryVersions();
    QCOMPARE(libraries.size(), std::size_t{6});
    for (const auto& [name, version] : libraries) {
      QVERIFY2(!version.empty() && version.front() >= '0' && version.front() <= '9', name.c_str());
      QVERIFY(text.contains(QString::fromStdString(name + " " + version)));
    }
  }
};

QTEST_MAIN(AboutBoxTest)
#include "AboutBoxTest.moc"
