#include "io/dicom/DicomSeriesReader.h"

#include <dcmtk/config/osconfig.h>
#include <dcmtk/dcmdata/dcfilefo.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <map>

#include "io/dicom/DicomFileProbe.h"
#include "io/dicom/DicomFileScanner.h"
#include "io/dicom/DicomHeaderReader.h"
#include "io/dicom/DicomParallelFor.h"
#include "io/dicom/DicomPixelDecoder.h"
#include "io/dicom/DicomSeriesGrouper.h"
#include "io/dicom/DicomSliceGeometry.h"
#include "io/dicom/DicomSliceResampler.h"
#include "model/LoadError.h"
#include "util/MemoryBudget.h"
#include "util/UidLabel.h"

namespace diaphane {
namespace {

constexpr double kScanShare = 0.2;  // progress after the header scan

std::vector<DicomSeries> findSeries(const LoadOptions& options, const std::string& path,
                                    Diagnostics& diagnostics) {
  DicomScanResult scanned = DicomFileScanner(options).scan(path, diagnostics);
  if (scanned.frames.empty()) {
    if (scanned.singleFileError) throw *scanned.singleFileError;
    throw LoadError(Diagnostic::of<DiagnosticCode::NoImageSeries>(path));
  }
  return DicomSeriesGrouper::group(std::move(scanned.frames), diagnostics);
}

const DicomSeries& chooseSeries(const std::vector<DicomSeries>& series, const std::string& key,
                                const std::string& path, Diagnostics& diagnostics) {
  if (!key.empty()) {
    const auto found = std::find_if(series.begin(), series.end(),
                                    [&](const DicomSeries& s) { return s.entry.key == key; });
    if (found == series.end()) {
      // The key is a UID: named by its hashed label only, as every message does.
      throw LoadError(Diagnostic::of<DiagnosticCode::SeriesNotFound>(
          path, {"series", UidLabel::of(key)}, {"count", std::to_string(series.size())}));
    }
    return *found;
  }
  const auto largest = std::max_element(
      series.begin(), series.end(),
      [](const DicomSeries& a, const DicomSeries& b) { return a.frames.size() < b.frames.size(); });
  if (series.size() > 1) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::MultipleSeries>(
        path, {"count", std::to_string(series.size())},
        {"chosen", UidLabel::of(largest->entry.key)}));
  }
  return *largest;
}

void requireBefore(std::chrono::steady_clock::time_point deadline, std::chrono::milliseconds limit,
                   const std::string& file) {
  if (std::chrono::steady_clock::now() < deadline) return;
  throw LoadError(Diagnostic::of<DiagnosticCode::DecompressionLimit>(
      file,
      {"reason", "decoding the series took longer than " + std::to_string(limit.count()) + " ms"}));
}

VolumeInfo volumeInfo(const DicomSeries& series, const DicomFrameHeader& first) {
  VolumeInfo info = first.file->info;
  info.fileCount = series.entry.fileCount;
  info.sourceFormat = "DICOM";
  info.valueUnit = info.modality == "CT" && first.hasRescale ? "HU" : "";
  return info;
}

}  // namespace

DicomSeriesReader::DicomSeriesReader(LoadOptions options) : options_(std::move(options)) {}

std::vector<DicomSeriesEntry> DicomSeriesReader::scan(const std::string& path,
                                                      Diagnostics& diagnostics) const {
  std::vector<DicomSeriesEntry> entries;
  try {
    for (const DicomSeries& series : findSeries(options_, path, diagnostics)) {
      entries.push_back(series.entry);
    }
  } catch (const LoadError& error) {
    if (error.diagnostic().code == DiagnosticCode::Cancelled) throw;
    diagnostics.add(error.diagnostic());  // nothing loadable: the caller sees why
  }
  return entries;
}

Volume DicomSeriesReader::read(const std::string& path, const std::string& seriesKey,
                               Diagnostics& diagnostics) const {
  const std::vector<DicomSeries> all = findSeries(options_, path, diagnostics);
  const DicomSeries& series = chooseSeries(all, seriesKey, path, diagnostics);
  const DicomSliceGeometry geometry(series.frames, diagnostics);
  const DicomFrameHeader& first = series.frames[geometry.sortedFrames().front()];
  const glm::ivec3 size = geometry.dimensions();
  const auto sliceSize = static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y);
  const auto frameCount = static_cast<std::uint64_t>(series.frames.size());
  (void)MemoryBudget::checkedProduct({sliceSize, static_cast<std::uint64_t>(size.z), 2},
                                     first.file->path, "volume");
  (void)MemoryBudget::checkedProduct({sliceSize, frameCount, 2}, first.file->path, "slices");

  // Decode into sorted order; a multi-frame file is decoded once for all its frames.
  std::vector<std::int16_t> sorted(sliceSize * series.frames.size());
  std::map<const DicomFileHeader*, std::vector<DicomFrameTarget>> byFile;
  const auto& order = geometry.sortedFrames();
  for (std::size_t k = 0; k < order.size(); ++k) {
    const DicomFrameHeader& frame = series.frames[order[k]];
    byFile[frame.file.get()].push_back(DicomFrameTarget{&frame, sorted.data() + k * sliceSize});
  }
  std::vector<std::pair<const DicomFileHeader*, std::vector<DicomFrameTarget>>> work(byFile.begin(),
                                                                                     byFile.end());
  std::atomic<std::uint64_t> clamped{0};
  const auto deadline = std::chrono::steady_clock::now() + options_.decodeTimeLimit;
  DicomParallelFor::run(
      work.size(), options_.threadCount(),
      [&](std::size_t index) {
        requireBefore(deadline, options_.decodeTimeLimit, work[index].first->path);
        clamped += DicomPixelDecoder::decode(*work[index].first, work[index].second);
      },
      [&](std::size_t done) {
        options_.report(kScanShare + (1.0 - kScanShare) * static_cast<double>(done) /
                                         static_cast<double>(work.size()),
                        path);
      });
  if (clamped > 0) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::ValuesClamped>(
        first.file->path, {"count", std::to_string(clamped.load())}));
  }
  std::vector<std::int16_t> voxels =
      geometry.resampled()
          ? DicomSliceResampler::resample(sorted, sliceSize, geometry.outputSlices())
          : std::move(sorted);
  Volume volume(size, geometry.indexToPatient(), std::move(voxels));
  volume.info = volumeInfo(series, first);
  return volume;
}

bool DicomSeriesReader::looksLikeDicom(const std::string& path) {
  if (DicomFileProbe::hasPreamble(path)) return true;
  if (!DicomFileProbe::mayBeDicom(path)) return false;
  try {
    DcmFileFormat fileFormat;
    DicomHeaderReader::load(fileFormat, path);
    return fileFormat.getDataset()->card() > 0;
  } catch (const LoadError&) {
    return false;
  }
}

}  // namespace diaphane
