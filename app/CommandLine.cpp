#include "CommandLine.h"

#include <QApplication>
#include <QCommandLineParser>
#include <cstdio>
#include <string>
#include <vector>

#include "InfoCommand.h"
#include "MainWindow.h"

namespace diaphane::app {
namespace {

bool isCommand(int argc, char** argv, const char* name) {
  return argc > 1 && std::string(argv[1]) == name;
}

int runInfoCommand(int argc, char** argv) {
  std::vector<std::string> paths;
  bool json = false;
  for (int i = 2; i < argc; ++i) {
    const std::string argument = argv[i];
    if (argument == "--json") {
      json = true;
    } else if (argument == "--help" || argument == "-h") {
      std::puts("Usage: diaphane info [--json] PATH...\n"
                "Describes the series, volumes, meshes, segmentations or case files at PATH.");
      return 0;
    } else {
      paths.push_back(argument);
    }
  }
  if (paths.empty()) {
    std::fputs("diaphane info: no path given (see diaphane info --help)\n", stderr);
    return 2;
  }
  return runInfo(paths, json);
}

int runGui(int argc, char** argv) {
  QApplication application(argc, argv);
  QApplication::setApplicationName(QStringLiteral("Diaphane"));
  QApplication::setApplicationVersion(QStringLiteral(DIAPHANE_VERSION));
  QCommandLineParser parser;
  parser.setApplicationDescription(QStringLiteral("Diaphane clinical workstation"));
  parser.addHelpOption();
  parser.addVersionOption();
  parser.addPositionalArgument(QStringLiteral("paths"), QStringLiteral("Case, volume, DICOM folder or meshes to open"));
  parser.process(application);
  ui::MainWindow window;
  window.show();
  return QApplication::exec();
}

}  // namespace

int run(int argc, char** argv) {
  if (isCommand(argc, argv, "info")) return runInfoCommand(argc, argv);
  if (isCommand(argc, argv, "--version")) {
    std::printf("diaphane %s\n", DIAPHANE_VERSION);
    return 0;
  }
  return runGui(argc, argv);
}

}  // namespace diaphane::app
