#include "CommandLine.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QLocale>
#include <QTimer>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "DemoCaseLocation.h"
#include "InfoCommand.h"
#include "MakeCaseCommand.h"
#include "RenderCommand.h"
#include "ui/Language.h"
#include "ui/MainWindow.h"
#include "ui/RenderView.h"
#include "util/HeapPolicy.h"

namespace diaphane::app {
namespace {

constexpr const char* kUsage =
    "Usage:\n"
    "  diaphane [PATH...] [--screenshot FILE.png] [--layout 3d|2x2|1+3] [--verbose]\n"
    "                                               open the GUI (the demo case without PATH)\n"
    "  diaphane info [--json] PATH...               describe series, volumes, meshes, cases\n"
    "  diaphane make-case OUT.diaphane.json [--name NAME] INPUT...\n"
    "                                               build a case file with extracted meshes\n"
    "  diaphane render CASE_OR_DATA --out IMAGE.png [--size WxH] [--step MM] [--preintegrated]\n"
    "           [--mode meshes|hybrid|volume|mip|depth-complexity] [--mesh-detail PX]\n"
    "           [--camera anterior|posterior|left|right|superior|inferior|CAMERA.json]\n"
    "           [--stats STATS.json]                render headless with the GL renderer\n"
    "  diaphane --version\n"
    "  diaphane --help\n";

bool isCommand(int argc, char** argv, const char* name) {
  return argc > 1 && std::string(argv[1]) == name;
}

bool wantsHelp(const std::string& argument) { return argument == "--help" || argument == "-h"; }

// A first argument that is neither an option nor an existing path is a mistyped command (or a
// path that is not there): the window would open on nothing, or abort without a display.
bool isNeitherCommandNorPath(int argc, char** argv) {
  if (argc < 2) return false;
  const std::string first = argv[1];
  if (first.empty() || first.front() == '-') return false;
  std::error_code error;
  return !std::filesystem::exists(first, error);
}

int refuseUnknownFirstArgument(const char* argument) {
  std::fprintf(stderr,
               "diaphane: '%s' is neither a command (info, make-case, render) nor an existing "
               "file or folder\n",
               argument);
  std::fputs(kUsage, stderr);
  return 2;
}

int runInfoCommand(int argc, char** argv) {
  std::vector<std::string> paths;
  bool json = false;
  for (int i = 2; i < argc; ++i) {
    const std::string argument = argv[i];
    if (wantsHelp(argument)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (argument == "--json") {
      json = true;
    } else {
      paths.push_back(argument);
    }
  }
  if (paths.empty()) {
    std::fputs("diaphane info: no path given\n", stderr);
    std::fputs(kUsage, stderr);
    return 2;
  }
  return runInfo(paths, json);
}

int runMakeCaseCommand(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::string name;
  for (int i = 2; i < argc; ++i) {
    const std::string argument = argv[i];
    if (wantsHelp(argument)) {
      std::fputs(kUsage, stdout);
      return 0;
    }
    if (argument == "--name" && i + 1 < argc) {
      name = argv[++i];
    } else {
      inputs.push_back(argument);
    }
  }
  if (inputs.size() < 2) {
    std::fputs("diaphane make-case: give the output case file and at least one input\n", stderr);
    return 2;
  }
  const std::string output = inputs.front();
  inputs.erase(inputs.begin());
  return runMakeCase(output, inputs, name);
}

// Saves the window to `path` once the case has loaded and the 3D view shows its full-quality
// frame (and the status bar its report), then quits: for docs and smoke tests.
void screenshotWhenLoaded(ui::MainWindow& window, const QString& path) {
  const auto save = [&window, path](bool ok) {
    QTimer::singleShot(500, &window, [&window, path, ok] {
      const bool saved = window.grab().save(path);
      std::fprintf(stderr, "screenshot %s: %s\n", saved ? "saved" : "failed", qPrintable(path));
      QApplication::exit(ok && saved ? 0 : 1);
    });
  };
  QObject::connect(&window, &ui::MainWindow::loadFinished, &window, [&window, save](bool ok) {
    auto* view = window.findChild<ui::RenderView*>(QStringLiteral("renderView"));
    if (!ok || view == nullptr) {
      save(ok);
      return;
    }
    auto connection = std::make_shared<QMetaObject::Connection>();
    *connection =
        QObject::connect(view, &ui::RenderView::frameConverged, &window, [connection, save] {
          QObject::disconnect(*connection);
          save(true);
        });
    view->update();
  });
}

// Qt aborts (exit 134) when its platform cannot reach a display; say so first, and how to get
// images without a window. Platforms other than X11 and Wayland are left to Qt.
bool displayMissing() {
  const auto value = [](const char* name) {
    const char* text = std::getenv(name);
    return std::string(text != nullptr ? text : "");
  };
  const std::string platform = value("QT_QPA_PLATFORM");
  if (platform.empty()) return value("DISPLAY").empty() && value("WAYLAND_DISPLAY").empty();
  if (platform == "xcb") return value("DISPLAY").empty();
  if (platform.rfind("wayland", 0) == 0) return value("WAYLAND_DISPLAY").empty();
  return false;
}

int refuseWithoutDisplay() {
  std::fputs(
      "diaphane: no display to open the window on (neither DISPLAY nor WAYLAND_DISPLAY is set); "
      "'diaphane render' draws images without a window\n",
      stderr);
  return 1;
}

int runGui(int argc, char** argv) {
  if (displayMissing()) return refuseWithoutDisplay();
  QApplication application(argc, argv);
  QApplication::setOrganizationName(QStringLiteral("Diaphane"));
  QApplication::setApplicationName(QStringLiteral("Diaphane"));
  QApplication::setApplicationVersion(QStringLiteral(DIAPHANE_VERSION));
  // The system language unless the user chose another (View > Language).
  ui::Language::apply(ui::Language::saved());
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Diaphane clinical workstation"));
  parser.addHelpOption();
  parser.addVersionOption();
  const QCommandLineOption screenshot(
      QStringLiteral("screenshot"),
      QStringLiteral("Save a PNG of the window once loaded, then quit."), QStringLiteral("file"));
  parser.addOption(screenshot);
  const QCommandLineOption layout(
      QStringLiteral("layout"), QStringLiteral("Arrange the views: 3d, 2x2 or 1+3 (the default)."),
      QStringLiteral("layout"));
  parser.addOption(layout);
  const QCommandLineOption verbose(
      QStringLiteral("verbose"),
      QStringLiteral("Let libraries log to the terminal (the OpenXR loader among them)."));
  parser.addOption(verbose);
  parser.addPositionalArgument(
      QStringLiteral("paths"),
      QStringLiteral("Case file, DICOM folder, volume, meshes or segmentation"));
  parser.process(application);
  // Read by the code that quiets noisy libraries (xr::OpenXrRuntimeProbe), before the window
  // makes its first check.
  if (parser.isSet(verbose)) qputenv("DIAPHANE_VERBOSE", "1");

  QStringList paths = parser.positionalArguments();
  if (paths.isEmpty()) {
    const std::string demo = findDemoCase(QCoreApplication::applicationFilePath().toStdString());
    if (!demo.empty()) paths.append(QString::fromStdString(demo));
  }
  ui::MainWindow window;
  if (parser.isSet(layout)) {
    const QStringList layouts{QStringLiteral("3d"), QStringLiteral("2x2"), QStringLiteral("1+3")};
    const auto index = layouts.indexOf(parser.value(layout));
    if (index < 0) {
      std::fprintf(stderr, "unknown layout '%s': use 3d, 2x2 or 1+3\n",
                   qPrintable(parser.value(layout)));
      return 2;
    }
    window.setViewLayout(static_cast<int>(index));
  }
  window.show();
  const bool scripted = parser.isSet(screenshot);
  if (scripted) screenshotWhenLoaded(window, parser.value(screenshot));
  // Work left by a session that died comes first; a scripted run asks nothing and leaves it for
  // the next interactive start.
  const bool restored = !scripted && window.offerRecovery(paths);
  if (!restored && !paths.isEmpty()) window.openPaths(paths, scripted);
  return QApplication::exec();
}

}  // namespace

int run(int argc, char** argv) {
  (void)HeapPolicy::applyToProcess();
  if (isCommand(argc, argv, "info")) return runInfoCommand(argc, argv);
  if (isCommand(argc, argv, "make-case")) return runMakeCaseCommand(argc, argv);
  if (isCommand(argc, argv, "render"))
    return runRender(std::vector<std::string>(argv + 2, argv + argc));
  if (isCommand(argc, argv, "--version")) {
    std::printf("diaphane %s\n", DIAPHANE_VERSION);
    return 0;
  }
  if (argc > 1 && wantsHelp(argv[1])) {
    std::fputs(kUsage, stdout);
    return 0;
  }
  if (isNeitherCommandNorPath(argc, argv)) return refuseUnknownFirstArgument(argv[1]);
  return runGui(argc, argv);
}

}  // namespace diaphane::app
