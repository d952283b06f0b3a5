// The Diaphane session that the autosave tests kill. It opens the demo case in the real window,
// makes undoable edits with the window's own widgets, waits until the autosave holds them, writes
// the edited case from memory to EXPECTED (what a recovery must bring back) and prints
// "AUTOSAVED <autosave path>". Then it waits to be killed ("crash"), or closes its window as a
// user would, answering "Discard" to the question about unsaved changes ("quit").
//
// Usage: ui_AutosaveChild crash|quit EXPECTED.diaphane.json
// The autosave folder is the one of QStandardPaths (XDG_DATA_HOME), shared with the test.
#include <QApplication>
#include <QComboBox>
#include <QMessageBox>
#include <QPushButton>
#include <QSlider>
#include <QTimer>
#include <QUndoStack>
#include <cstdio>

#include "TestData.h"
#include "io/CaseFile.h"
#include "ui/CaseAutosave.h"
#include "ui/MainWindow.h"
#include "ui/RenderView.h"

using diaphane::ui::MainWindow;

namespace {

void drag(QSlider* slider, const std::vector<int>& values) {
  slider->setSliderDown(true);
  for (const int value : values) slider->setValue(value);
  slider->setSliderDown(false);
}

// Four kinds of edit: the render mode, the window level, a segment's opacity and the camera;
// four history entries.
bool editTheCase(MainWindow& window) {
  auto* mode = window.findChild<QComboBox*>(QStringLiteral("renderMode"));
  auto* level = window.findChild<QSlider*>(QStringLiteral("windowLevel"));
  auto* opacity = window.findChild<QSlider*>(QStringLiteral("segmentOpacity3"));
  auto* view = window.findChild<diaphane::ui::RenderView*>(QStringLiteral("renderView"));
  if (mode == nullptr || level == nullptr || opacity == nullptr || view == nullptr) return false;
  mode->setCurrentIndex(2);
  drag(level, {60, 90, 150});
  drag(opacity, {60, 45});  // the demo has it at 25
  view->goToStandardView(QStringLiteral("left"), QStringLiteral("Left"));
  return window.undoStack()->count() == 4;
}

// Answers the question about unsaved changes with "Discard", as a user quitting would.
void closeDiscardingChanges(MainWindow& window) {
  auto* answer = new QTimer(&window);
  QObject::connect(answer, &QTimer::timeout, &window, [] {
    if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
      if (QAbstractButton* discard = box->button(QMessageBox::Discard)) discard->click();
    }
  });
  answer->start(50);
  window.close();
}

int fail(const char* why) {
  std::printf("FAILED %s\n", why);
  std::fflush(stdout);
  return 1;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication application(argc, argv);
  // The same names as AutosaveRecoveryGLTest, so that both use one autosave folder.
  QApplication::setOrganizationName(QStringLiteral("Diaphane"));
  QApplication::setApplicationName(QStringLiteral("DiaphaneAutosaveTest"));
  const QStringList arguments = QApplication::arguments();
  if (arguments.size() != 3)
    return fail("usage: ui_AutosaveChild crash|quit EXPECTED.diaphane.json");
  const bool quit = arguments[1] == QStringLiteral("quit");
  const std::string expected = arguments[2].toStdString();

  MainWindow window;
  window.autosave()->setDelay(300);
  window.resize(900, 600);
  window.show();
  QObject::connect(
      window.autosave(), &diaphane::ui::CaseAutosave::written, &window,
      [&window, expected, quit](const QString& path) {
        diaphane::CaseFile::write(*window.currentCase(), expected);
        std::printf("AUTOSAVED %s\n", qPrintable(path));
        std::fflush(stdout);
        if (quit) QTimer::singleShot(0, &window, [&window] { closeDiscardingChanges(window); });
      },
      Qt::SingleShotConnection);
  QObject::connect(&window, &MainWindow::loadFinished, &window, [&window](bool loaded) {
    if (!loaded || !editTheCase(window))
      QApplication::exit(fail("cannot open or edit the demo case"));
  });
  window.openPaths(
      {QString::fromStdString(diaphane::test::repoPath("data/demo/demo.diaphane.json"))}, true);
  return QApplication::exec();
}
