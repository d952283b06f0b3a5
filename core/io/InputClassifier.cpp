#include "io/InputClassifier.h"

#include <filesystem>

#include "io/CaseFile.h"
#include "io/dicom/DicomSeriesReader.h"
#include "io/mesh/MeshFileReader.h"
#include "io/segmentation/SegmentationReader.h"
#include "io/volume/VolumeFileReader.h"

namespace diaphane {

InputKind InputClassifier::classify(const std::string& path) {
  std::error_code error;
  if (!std::filesystem::exists(path, error)) return InputKind::Unknown;
  // Segmentations first: a mask folder is a folder and a label map is a volume file.
  if (SegmentationReader::looksLikeSegmentation(path)) return InputKind::Segmentation;
  if (std::filesystem::is_directory(path, error)) return InputKind::Dicom;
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

}  // namespace diaphane
