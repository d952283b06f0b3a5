#include "io/dicom/DicomSeriesGrouper.h"

#include <cmath>
#include <map>
#include <set>

#include "io/dicom/DicomSliceGeometry.h"
#include "model/LoadError.h"
#include "util/UidLabel.h"

namespace diaphane {
namespace {

constexpr double kOrientationTolerance = 1e-4;  // direction cosine components
constexpr double kSpacingTolerance = 1e-4;      // mm

bool close(const glm::dvec3& a, const glm::dvec3& b) {
  return glm::all(glm::lessThanEqual(glm::abs(a - b), glm::dvec3(kOrientationTolerance)));
}

}  // namespace

bool DicomSeriesGrouper::sameGeometry(const DicomFrameHeader& a, const DicomFrameHeader& b) {
  return a.file->rows == b.file->rows && a.file->columns == b.file->columns &&
         close(a.rowCosine, b.rowCosine) && close(a.columnCosine, b.columnCosine) &&
         std::abs(a.pixelSpacing.x - b.pixelSpacing.x) <= kSpacingTolerance &&
         std::abs(a.pixelSpacing.y - b.pixelSpacing.y) <= kSpacingTolerance;
}

void DicomSeriesGrouper::describe(DicomSeries& series) {
  const DicomFrameHeader& first = series.frames.front();
  const VolumeInfo& info = first.file->info;
  series.entry.studyInstanceUid = info.studyInstanceUid;
  series.entry.seriesInstanceUid = info.seriesInstanceUid;
  series.entry.seriesDescription = info.seriesDescription;
  series.entry.modality = info.modality;
  std::set<std::string> files;
  for (const auto& frame : series.frames) files.insert(frame.file->path);
  series.entry.fileCount = static_cast<int>(files.size());
  // The grid read() will produce; a series that cannot be placed still lists its frames.
  try {
    Diagnostics ignored;
    series.entry.dimensions = DicomSliceGeometry(series.frames, ignored).dimensions();
  } catch (const LoadError&) {
    series.entry.dimensions =
        glm::ivec3(first.file->columns, first.file->rows, static_cast<int>(series.frames.size()));
  }
}

std::vector<DicomSeries> DicomSeriesGrouper::group(std::vector<DicomFrameHeader> frames,
                                                   Diagnostics& diagnostics) {
  std::vector<DicomSeries> result;
  std::map<std::pair<std::string, std::string>, std::vector<std::size_t>> byUid;
  std::vector<std::pair<std::string, std::string>> uidOrder;
  for (auto& frame : frames) {
    const auto uid =
        std::make_pair(frame.file->info.studyInstanceUid, frame.file->info.seriesInstanceUid);
    auto& splits = byUid[uid];
    if (splits.empty()) uidOrder.push_back(uid);
    auto target = std::find_if(splits.begin(), splits.end(), [&](std::size_t index) {
      return sameGeometry(result[index].frames.front(), frame);
    });
    if (target == splits.end()) {
      splits.push_back(result.size());
      result.emplace_back();
      target = splits.end() - 1;
    }
    result[*target].frames.push_back(std::move(frame));
  }
  std::set<std::string> usedKeys;
  std::vector<DicomSeries> ordered;
  for (const auto& uid : uidOrder) {
    const auto& splits = byUid[uid];
    for (std::size_t split = 0; split < splits.size(); ++split) {
      DicomSeries& series = result[splits[split]];
      std::string base = uid.second.empty() ? std::string("unknown-series") : uid.second;
      std::string key = split == 0 ? base : base + "#" + std::to_string(split + 1);
      // The same series UID in two studies (a broken export) must still get distinct keys.
      for (int suffix = 2; usedKeys.count(key) != 0; ++suffix) {
        key = base + "#" + std::to_string(split + 1) + "." + std::to_string(suffix);
      }
      usedKeys.insert(key);
      series.entry.key = key;
      describe(series);
      ordered.push_back(std::move(series));
    }
    if (splits.size() > 1) {
      diagnostics.warn(Diagnostic::of<DiagnosticCode::SeriesSplit>(
          ordered.back().frames.front().file->path,
          {"reason", "series " + UidLabel::of(uid.second) + " in " + std::to_string(splits.size()) +
                         " parts, as orientation, matrix or pixel spacing changes"}));
    }
  }
  return ordered;
}

}  // namespace diaphane
