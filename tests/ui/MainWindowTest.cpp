// The window opens the bundled demo case in the background and shows it; a failed load reports
// the file and the reason and leaves the open case untouched.
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QLineEdit>
#include <QTreeWidget>
#include <QtTest>
#include <fstream>

#include "MainWindow.h"
#include "SliceView.h"
#include "TestData.h"

using diaphane::ui::MainWindow;

namespace {

QString demoCase() {
  return QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"));
}

bool loadQuietly(MainWindow& window, const QStringList& paths) {
  QSignalSpy finished(&window, &MainWindow::loadFinished);
  window.openPaths(paths, true);
  if (!finished.wait(120000)) return false;
  return finished.first().first().toBool();
}

}  // namespace

class MainWindowTest : public QObject {
  Q_OBJECT
 private slots:
  void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

  void opensTheDemoCase() {
    MainWindow window;
    window.show();
    QVERIFY(loadQuietly(window, {demoCase()}));
    const diaphane::Case* shown = window.currentCase();
    QVERIFY(shown != nullptr && shown->volume != nullptr);
    QVERIFY(shown->segments.size() >= 20);
    auto* list = window.findChild<QTreeWidget*>(QStringLiteral("segmentList"));
    QVERIFY(list != nullptr);
    QCOMPARE(list->topLevelItemCount(), static_cast<int>(shown->segments.size()));
    // The filter box narrows the list to matching names.
    auto* filter = window.findChild<QLineEdit*>(QStringLiteral("segmentFilter"));
    QVERIFY(filter != nullptr);
    filter->setText(QStringLiteral("liver"));
    int visible = 0;
    for (int i = 0; i < list->topLevelItemCount(); ++i) visible += list->topLevelItem(i)->isHidden() ? 0 : 1;
    QCOMPARE(visible, 1);
    auto* slices = window.findChild<diaphane::ui::SliceView*>(QStringLiteral("sliceView"));
    QVERIFY(slices != nullptr);
    QCOMPARE(slices->sliceCount(), shown->volume->dimensions().z);
  }

  void failedLoadKeepsTheOpenCase() {
    MainWindow window;
    QVERIFY(loadQuietly(window, {demoCase()}));
    const diaphane::Case* before = window.currentCase();
    QTemporaryDir dir;
    const QString broken = dir.filePath(QStringLiteral("broken.nii"));
    std::ofstream(broken.toStdString(), std::ios::binary) << "this is not a NIfTI file";
    QVERIFY(!loadQuietly(window, {broken}));
    QCOMPARE(window.currentCase(), before);
    QVERIFY2(window.lastError().contains(QStringLiteral("broken.nii")), qPrintable(window.lastError()));
  }
};

QTEST_MAIN(MainWindowTest)
#include "MainWindowTest.moc"
