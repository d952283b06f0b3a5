#include "io/CaseLoader.h"

#include <filesystem>
#include <map>

#include "geometry/SurfaceExtractor.h"
#include "io/CaseFile.h"
#include "io/InputClassifier.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/mesh/MeshFileReader.h"
#include "io/segmentation/SegmentationReader.h"
#include "io/segmentation/Terminology.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;

MeshSpace meshSpace(const std::string& space) {
  if (space == "RAS") return MeshSpace::Ras;
  if (space == "LPS") return MeshSpace::Lps;
  return MeshSpace::FromFile;
}

std::string displayStem(const std::string& path) {
  fs::path name = fs::path(path).filename();
  // "liver.nii.gz" and "liver.vtk" both give "liver".
  while (name.has_extension()) name = name.stem();
  return name.string();
}

Segment meshSegment(const std::string& path, Diagnostics& diagnostics) {
  Segment segment;
  segment.source = SegmentSource{SegmentSourceKind::MeshFile, fs::absolute(path).string(), 0, ""};
  const LabelDescription description = Terminology::describe(displayStem(path));
  segment.name = description.name;
  segment.defaultColor = description.color;
  segment.terminologyCode = description.terminologyCode;
  segment.mesh = std::make_shared<const Mesh>(MeshFileReader::read(path, diagnostics));
  return segment;
}

void addVolume(Case& result, const std::string& path, Diagnostics& diagnostics,
               const LoadOptions& options) {
  if (result.volume) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::FileSkipped>(
        path, {"reason", "a case holds one image, and one is already open"}));
    return;
  }
  result.volumeSource = VolumeSource{fs::absolute(path).string(), ""};
  result.volume =
      std::make_shared<const Volume>(CaseLoader::loadVolume(path, "", diagnostics, options));
}

void addInput(Case& result, const std::string& path, Diagnostics& diagnostics,
              const LoadOptions& options) {
  switch (InputClassifier::classify(path)) {
    case InputKind::Dicom:
    case InputKind::VolumeFile: addVolume(result, path, diagnostics, options); return;
    case InputKind::Segmentation: {
      auto segments = SegmentationReader::read(path, diagnostics, options);
      for (auto& segment : segments) result.segments.push_back(std::move(segment));
      return;
    }
    case InputKind::MeshFile: result.segments.push_back(meshSegment(path, diagnostics)); return;
    case InputKind::CaseFile:
      throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
          path, {"reason", "a case file must be opened on its own"}));
    case InputKind::Unknown: break;
  }
  std::error_code error;
  if (!fs::exists(path, error)) throw LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(path));
  throw LoadError(Diagnostic::of<DiagnosticCode::UnknownFormat>(path));
}

// Label-map segments of one file share one read of that file.
std::shared_ptr<const Volume> cachedLabels(
    std::map<std::string, std::shared_ptr<const Volume>>& cache, const std::string& path,
    Diagnostics& diagnostics) {
  auto found = cache.find(path);
  if (found != cache.end()) return found->second;
  auto labels = std::make_shared<const Volume>(VolumeFileReader::read(path, diagnostics));
  cache.emplace(path, labels);
  return labels;
}

void loadSegmentMesh(Segment& segment, std::map<std::string, std::shared_ptr<const Volume>>& cache,
                     Diagnostics& diagnostics) {
  const SegmentSource& source = segment.source;
  if (source.kind == SegmentSourceKind::MeshFile) {
    segment.mesh = std::make_shared<const Mesh>(
        MeshFileReader::read(source.path, diagnostics, MeshReadOptions{meshSpace(source.space)}));
    return;
  }
  // A mask's label 0 takes every non-zero voxel, as SurfaceExtractor defines it.
  const auto labels = cachedLabels(cache, source.path, diagnostics);
  segment.mesh = std::make_shared<const Mesh>(SurfaceExtractor::extract(*labels, source.label));
  if (segment.mesh->triangleCount() == 0) {
    diagnostics.warn(
        Diagnostic::of<DiagnosticCode::SegmentEmpty>(source.path, {"name", segment.name}));
  }
}

}  // namespace

Volume CaseLoader::loadVolume(const std::string& path, const std::string& seriesKey,
                              Diagnostics& diagnostics, const LoadOptions& options) {
  switch (InputClassifier::classify(path)) {
    case InputKind::VolumeFile: return VolumeFileReader::read(path, diagnostics, options);
    case InputKind::Dicom: return DicomSeriesReader(options).read(path, seriesKey, diagnostics);
    default: break;
  }
  std::error_code error;
  if (!fs::exists(path, error)) throw LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(path));
  throw LoadError(Diagnostic::of<DiagnosticCode::UnknownFormat>(path));
}

void CaseLoader::loadSources(Case& manifest, Diagnostics& diagnostics, const LoadOptions& options) {
  if (!manifest.volumeSource.path.empty()) {
    manifest.volume = std::make_shared<const Volume>(loadVolume(
        manifest.volumeSource.path, manifest.volumeSource.seriesUid, diagnostics, options));
  }
  std::map<std::string, std::shared_ptr<const Volume>> labelCache;
  const double count = static_cast<double>(manifest.segments.size());
  for (std::size_t i = 0; i < manifest.segments.size(); ++i) {
    options.report(static_cast<double>(i) / count, manifest.segments[i].source.path);
    loadSegmentMesh(manifest.segments[i], labelCache, diagnostics);
  }
  manifest.syncAppearances();
}

Case CaseLoader::open(const std::vector<std::string>& paths, Diagnostics& diagnostics,
                      const LoadOptions& options) {
  if (paths.empty()) throw LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(""));
  if (paths.size() == 1 && InputClassifier::classify(paths.front()) == InputKind::CaseFile) {
    Case manifest =
        CaseFile::readManifest(InputClassifier::caseFileFor(paths.front()), diagnostics);
    loadSources(manifest, diagnostics, options);
    return manifest;
  }
  Case result;
  result.name = displayStem(paths.front());
  for (const auto& path : paths) addInput(result, path, diagnostics, options);
  result.syncAppearances();
  return result;
}

}  // namespace diaphane
