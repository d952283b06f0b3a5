#include "io/InputClassifier.h"

#include <algorithm>
#include <filesystem>

#include "io/CaseFile.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/mesh/MeshFileReader.h"
#include "io/segmentation/SegmentationReader.h"
#include "io/volume/VolumeFileReader.h"
#include "model/LoadError.h"

namespace diaphane {
namespace {

namespace fs = std::filesystem;

constexpr std::string_view kCaseFileSuffix = ".diaphane.json";

bool hasCaseFileName(const fs::path& path) {
  const std::string name = path.filename().string();
  return name.size() > kCaseFileSuffix.size() && name.ends_with(kCaseFileSuffix);
}

std::string fileNames(const std::vector<std::string>& paths) {
  std::string names;
  for (const std::string& path : paths) {
    if (!names.empty()) names += ", ";
    names += fs::path(path).filename().string();
  }
  return names;
}

}  // namespace

InputKind InputClassifier::classify(const std::string& path) {
  std::error_code error;
  if (!fs::exists(path, error)) return InputKind::Unknown;
  const bool folder = fs::is_directory(path, error);
  if (folder && !caseFilesIn(path).empty()) return InputKind::CaseFile;
  // Segmentations next: a mask folder is a folder and a label map is a volume file.
  if (SegmentationReader::looksLikeSegmentation(path)) return InputKind::Segmentation;
  if (folder) return InputKind::Dicom;
  if (CaseFile::looksLikeCaseFile(path)) return InputKind::CaseFile;
  if (VolumeFileReader::canRead(path)) return InputKind::VolumeFile;
  if (MeshFileReader::canRead(path)) return InputKind::MeshFile;
  if (DicomSeriesReader::looksLikeDicom(path)) return InputKind::Dicom;
  return InputKind::Unknown;
}

const char* InputClassifier::name(InputKind kind) {
  switch (kind) {
    case InputKind::CaseFile: return "case";
    case InputKind::Dicom: return "dicom";
    case InputKind::VolumeFile: return "volume";
    case InputKind::Segmentation: return "segmentation";
    case InputKind::MeshFile: return "mesh";
    case InputKind::Unknown: return "unknown";
  }
  return "unknown";
}

std::vector<std::string> InputClassifier::caseFilesIn(const std::string& folder) {
  std::vector<std::string> found;
  std::error_code error;
  if (!fs::is_directory(folder, error)) return found;
  for (fs::directory_iterator it(folder, error), end; !error && it != end; it.increment(error)) {
    if (hasCaseFileName(it->path()) && it->is_regular_file(error))
      found.push_back(it->path().string());
  }
  std::sort(found.begin(), found.end());
  return found;
}

std::string InputClassifier::caseFileFor(const std::string& path) {
  const std::vector<std::string> found = caseFilesIn(path);
  if (found.empty()) return path;
  if (found.size() == 1) return found.front();
  throw LoadError(Diagnostic::of<DiagnosticCode::CaseFolderAmbiguous>(
      path, {"count", std::to_string(found.size())}, {"files", fileNames(found)}));
}

}  // namespace diaphane
