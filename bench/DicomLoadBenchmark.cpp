// Times DicomSeriesReader against dcm2niix on the same series, in the same run, alternating:
// one warm-up of each, then N timed repetitions of each, and reports medians and their ratio.
//
// Usage: diaphane-bench-dicom [series folder] [repetitions]
// Default: the Philips head phantom (140 slices 512x512) of the shared data, 7 repetitions.
#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <algorithm>
#include <cstdio>
#include <vector>

#include "io/dicom/DicomSeriesReader.h"
#include "model/LoadError.h"

using namespace diaphane;

namespace {

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

// Milliseconds for one full load into memory, including the header scan.
double timeOurs(const std::string& folder, glm::ivec3& dimensions) {
  QElapsedTimer timer;
  timer.start();
  Diagnostics diagnostics;
  const Volume volume = DicomSeriesReader().read(folder, "", diagnostics);
  const double elapsed = double(timer.nsecsElapsed()) / 1e6;
  dimensions = volume.dimensions();
  return elapsed;
}

// Milliseconds for dcm2niix to convert the folder to an uncompressed NIfTI in a fresh temp dir.
double timeDcm2niix(const QString& executable, const QString& folder) {
  QTemporaryDir output;
  QProcess process;
  process.setProcessChannelMode(QProcess::MergedChannels);
  QElapsedTimer timer;
  timer.start();
  process.start(executable, {"-z", "n", "-b", "n", "-o", output.path(), folder});
  if (!process.waitForFinished(120000) || process.exitCode() != 0) {
    std::fprintf(stderr, "dcm2niix failed (exit %d)\n", process.exitCode());
    return -1.0;
  }
  return double(timer.nsecsElapsed()) / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  const QStringList args = app.arguments();
  QString shared = qEnvironmentVariable("DIAPHANE_SHARED_DATA", DIAPHANE_SHARED_DATA_DEFAULT);
  const QString folder =
      args.size() > 1 ? args[1] : QDir(shared).filePath("philips-head-phantom-ct/series");
  const int repetitions = args.size() > 2 ? std::max(1, args[2].toInt()) : 7;
  const QString dcm2niix = QStandardPaths::findExecutable("dcm2niix");
  if (dcm2niix.isEmpty()) {
    std::fprintf(stderr, "dcm2niix not found on PATH\n");
    return 2;
  }
  const std::string path = folder.toStdString();
  glm::ivec3 dimensions{0};
  try {
    (void)timeOurs(path, dimensions);  // warm-up: file cache, codec registration
  } catch (const LoadError& error) {
    std::fprintf(stderr, "%s\n", describe(error.diagnostic()).c_str());
    return 1;
  }
  if (timeDcm2niix(dcm2niix, folder) < 0.0) return 1;
  std::vector<double> ours;
  std::vector<double> theirs;
  for (int run = 0; run < repetitions; ++run) {
    ours.push_back(timeOurs(path, dimensions));
    theirs.push_back(timeDcm2niix(dcm2niix, folder));
    if (theirs.back() < 0.0) return 1;
  }
  const double oursMedian = median(ours);
  const double theirsMedian = median(theirs);
  std::printf("series: %s (%d x %d x %d)\n", qPrintable(QDir(folder).dirName()), dimensions.x,
              dimensions.y, dimensions.z);
  std::printf("repetitions: %d each, alternating, after one warm-up each\n", repetitions);
  std::printf("DicomSeriesReader median: %.1f ms\n", oursMedian);
  std::printf("dcm2niix -z n median:     %.1f ms\n", theirsMedian);
  std::printf("ratio ours/dcm2niix:      %.2f\n", oursMedian / theirsMedian);
  return 0;
}
