#include "model/Diagnostic.h"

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

namespace {

std::string summary(const Diagnostic& d) {
  const auto p = [&d](const char* name) { return d.param(name); };
  switch (d.code) {
    case DiagnosticCode::FileNotFound: return "file not found";
    case DiagnosticCode::FileUnreadable: return "cannot read: " + p("reason");
    case DiagnosticCode::UnknownFormat: return "unknown file format";
    case DiagnosticCode::Truncated:
      return "truncated: " + p("what") + " needs " + p("expected") + " bytes, file has " +
             p("actual");
    case DiagnosticCode::Malformed: return "malformed: " + p("reason");
    case DiagnosticCode::SizeOverBudget:
      return p("what") + " needs " + p("bytes") + " bytes, over the memory budget of " +
             p("budget");
    case DiagnosticCode::SizeMismatch: return "size mismatch: " + p("reason");
    case DiagnosticCode::UnsupportedTransferSyntax:
      return "unsupported transfer syntax " + p("uid") + " (" + p("name") + ")";
    case DiagnosticCode::UnsupportedPixelData: return "unsupported pixel data: " + p("reason");
    case DiagnosticCode::DecodeFailed: return "cannot decode pixel data: " + p("reason");
    case DiagnosticCode::DecompressionLimit: return "decompression stopped: " + p("reason");
    case DiagnosticCode::NoImageSeries: return "no image series found";
    case DiagnosticCode::DuplicateSlicePosition:
      return "duplicate slice position at " + p("position") + " mm along the normal";
    case DiagnosticCode::UnevenSliceSpacing:
      return "slice spacing varies from " + p("min") + " to " + p("max") +
             " mm; slices are placed at their true positions";
    case DiagnosticCode::MissingSlices:
      return p("count") + " slice(s) appear to be missing near " + p("position") + " mm";
    case DiagnosticCode::GantryTilt:
      return "gantry tilt of " + p("degrees") + " degrees; the sheared geometry is kept";
    case DiagnosticCode::SeriesSplit: return "series split by geometry: " + p("reason");
    case DiagnosticCode::FileSkipped: return "file skipped: " + p("reason");
    case DiagnosticCode::ValuesClamped:
      return p("count") + " voxel value(s) outside the int16 range were clamped";
    case DiagnosticCode::DicomdirFallback: return "DICOMDIR unusable, folder scanned instead: " + p("reason");
    case DiagnosticCode::CharacterSetConverted: return "character set: " + p("reason");
    case DiagnosticCode::MultipleSeries: return p("count") + " series found; using " + p("chosen");
    case DiagnosticCode::GeometryMismatch: return "geometry mismatch: " + p("reason");
    case DiagnosticCode::MeshEmpty: return "mesh has no triangles";
    case DiagnosticCode::MeshNormalsComputed: return "normals were missing and have been computed";
    case DiagnosticCode::MeshCoordinateSystem: return "coordinates: " + p("reason");
    case DiagnosticCode::MeshUnits: return "units: " + p("reason");
    case DiagnosticCode::SegmentEmpty: return "segment '" + p("name") + "' is empty";
    case DiagnosticCode::CaseFileInvalid: return "invalid case file: " + p("reason");
    case DiagnosticCode::WriteFailed: return "cannot write: " + p("reason");
    case DiagnosticCode::Cancelled: return "cancelled";
  }
  return "problem";
}

}  // namespace

std::string describe(const Diagnostic& diagnostic) {
  std::string text = severityName(diagnostic.severity);
  text += ": ";
  if (!diagnostic.file.empty()) text += diagnostic.file + ": ";
  return text + summary(diagnostic);
}

}  // namespace diaphane
