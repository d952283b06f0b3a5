#include "model/Diagnostic.h"

#include "util/TranslateNoop.h"

namespace diaphane {

std::string Diagnostic::param(const std::string& name) const {
  for (const auto& [key, value] : params) {
    if (key == name) return value;
  }
  return {};
}

const char* codeName(DiagnosticCode code) {
  switch (code) {
    case DiagnosticCode::FileNotFound: return "file-not-found";
    case DiagnosticCode::FileUnreadable: return "file-unreadable";
    case DiagnosticCode::UnknownFormat: return "unknown-format";
    case DiagnosticCode::Truncated: return "truncated";
    case DiagnosticCode::Malformed: return "malformed";
    case DiagnosticCode::SizeOverBudget: return "size-over-budget";
    case DiagnosticCode::SizeMismatch: return "size-mismatch";
    case DiagnosticCode::UnsupportedTransferSyntax: return "unsupported-transfer-syntax";
    case DiagnosticCode::UnsupportedPixelData: return "unsupported-pixel-data";
    case DiagnosticCode::DecodeFailed: return "decode-failed";
    case DiagnosticCode::DecompressionLimit: return "decompression-limit";
    case DiagnosticCode::NoImageSeries: return "no-image-series";
    case DiagnosticCode::DuplicateSlicePosition: return "duplicate-slice-position";
    case DiagnosticCode::UnevenSliceSpacing: return "uneven-slice-spacing";
    case DiagnosticCode::MissingSlices: return "missing-slices";
    case DiagnosticCode::GantryTilt: return "gantry-tilt";
    case DiagnosticCode::SeriesSplit: return "series-split";
    case DiagnosticCode::FileSkipped: return "file-skipped";
    case DiagnosticCode::ValuesClamped: return "values-clamped";
    case DiagnosticCode::DicomdirFallback: return "dicomdir-fallback";
    case DiagnosticCode::CharacterSetConverted: return "character-set";
    case DiagnosticCode::MultipleSeries: return "multiple-series";
    case DiagnosticCode::GeometryMismatch: return "geometry-mismatch";
    case DiagnosticCode::MeshEmpty: return "mesh-empty";
    case DiagnosticCode::MeshNormalsComputed: return "mesh-normals-computed";
    case DiagnosticCode::MeshCoordinateSystem: return "mesh-coordinate-system";
    case DiagnosticCode::MeshUnits: return "mesh-units";
    case DiagnosticCode::SegmentEmpty: return "segment-empty";
    case DiagnosticCode::CaseFileInvalid: return "case-file-invalid";
    case DiagnosticCode::WriteFailed: return "write-failed";
    case DiagnosticCode::Cancelled: return "cancelled";
  }
  return "unknown";
}

const char* severityName(Severity severity) {
  switch (severity) {
    case Severity::Info: return "info";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

const char* messageTemplate(DiagnosticCode code) {
  switch (code) {
    case DiagnosticCode::FileNotFound: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "file not found");
    case DiagnosticCode::FileUnreadable: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "cannot read: {reason}");
    case DiagnosticCode::UnknownFormat: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "unknown file format");
    case DiagnosticCode::Truncated: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "truncated: {what} needs {expected} bytes, file has {actual}");
    case DiagnosticCode::Malformed: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "malformed: {reason}");
    case DiagnosticCode::SizeOverBudget: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "{what} needs {bytes} bytes, over the memory budget of {budget}");
    case DiagnosticCode::SizeMismatch: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "size mismatch: {reason}");
    case DiagnosticCode::UnsupportedTransferSyntax: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "unsupported transfer syntax {uid} ({name})");
    case DiagnosticCode::UnsupportedPixelData: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "unsupported pixel data: {reason}");
    case DiagnosticCode::DecodeFailed: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "cannot decode pixel data: {reason}");
    case DiagnosticCode::DecompressionLimit: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "decompression stopped: {reason}");
    case DiagnosticCode::NoImageSeries: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "no image series found");
    case DiagnosticCode::DuplicateSlicePosition: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "duplicate slice position at {position} mm along the normal");
    case DiagnosticCode::UnevenSliceSpacing: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "slice spacing varies from {min} to {max} mm; slices are placed at their true positions");
    case DiagnosticCode::MissingSlices: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "{count} slice(s) appear to be missing near {position} mm");
    case DiagnosticCode::GantryTilt: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "gantry tilt of {degrees} degrees; the sheared geometry is kept");
    case DiagnosticCode::SeriesSplit: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "series split by geometry: {reason}");
    case DiagnosticCode::FileSkipped: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "file skipped: {reason}");
    case DiagnosticCode::ValuesClamped: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "{count} voxel value(s) outside the int16 range were clamped");
    case DiagnosticCode::DicomdirFallback: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "DICOMDIR unusable, folder scanned instead: {reason}");
    case DiagnosticCode::CharacterSetConverted: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "character set: {reason}");
    case DiagnosticCode::MultipleSeries: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "{count} series found; using {chosen}");
    case DiagnosticCode::GeometryMismatch: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "geometry mismatch: {reason}");
    case DiagnosticCode::MeshEmpty: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "mesh has no triangles");
    case DiagnosticCode::MeshNormalsComputed: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "normals were missing and have been computed");
    case DiagnosticCode::MeshCoordinateSystem: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "coordinates: {reason}");
    case DiagnosticCode::MeshUnits: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "units: {reason}");
    case DiagnosticCode::SegmentEmpty: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "segment '{name}' is empty");
    case DiagnosticCode::CaseFileInvalid: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "invalid case file: {reason}");
    case DiagnosticCode::WriteFailed: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "cannot write: {reason}");
    case DiagnosticCode::Cancelled: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "cancelled");
  }
  return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "problem");
}

std::string fillTemplate(const std::string& text, const Diagnostic& diagnostic) {
  std::string result;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const std::size_t close = text[i] == '{' ? text.find('}', i) : std::string::npos;
    if (close == std::string::npos) {
      result += text[i];
      continue;
    }
    result += diagnostic.param(text.substr(i + 1, close - i - 1));
    i = close;
  }
  return result;
}

std::string describe(const Diagnostic& diagnostic) {
  std::string text = severityName(diagnostic.severity);
  text += ": ";
  if (!diagnostic.file.empty()) text += diagnostic.file + ": ";
  return text + fillTemplate(messageTemplate(diagnostic.code), diagnostic);
}

}  // namespace diaphane
