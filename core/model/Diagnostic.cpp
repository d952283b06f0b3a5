#include "model/Diagnostic.h"

#include <algorithm>

#include "util/TranslateNoop.h"

namespace diaphane {

Diagnostic::Diagnostic(DiagnosticCode madeCode, std::string path, Parameters values)
    : code(madeCode), file(std::move(path)), params(std::move(values)) {}

Diagnostic Diagnostic::withReason(ReasonCode reasonCode, std::string path, std::string reason) {
  return Diagnostic(reasonCode.code(), std::move(path), {{"reason", std::move(reason)}});
}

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
    case DiagnosticCode::SeriesNotFound: return "series-not-found";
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
    case DiagnosticCode::CaseFolderAmbiguous: return "case-folder-ambiguous";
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

constexpr const char* englishTemplate(DiagnosticCode code) {
  switch (code) {
    case DiagnosticCode::FileNotFound:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "file not found");
    case DiagnosticCode::FileUnreadable:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "cannot read: {reason}");
    case DiagnosticCode::UnknownFormat:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "unknown file format");
    case DiagnosticCode::Truncated:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic",
                                     "truncated: {what} needs {expected}, the file has {actual}");
    case DiagnosticCode::Malformed:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "malformed: {reason}");
    case DiagnosticCode::SizeOverBudget:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic",
                                     "{what} needs {size}, over the limit of {limit}");
    case DiagnosticCode::SizeMismatch:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "size mismatch: {reason}");
    case DiagnosticCode::UnsupportedTransferSyntax:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "unsupported transfer syntax {uid} ({name})");
    case DiagnosticCode::UnsupportedPixelData:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "unsupported pixel data: {reason}");
    case DiagnosticCode::DecodeFailed:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "cannot decode pixel data: {reason}");
    case DiagnosticCode::DecompressionLimit:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "decompression stopped: {reason}");
    case DiagnosticCode::NoImageSeries:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "no image series found");
    case DiagnosticCode::SeriesNotFound:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic",
                                     "series {series} is not among the {count} series found");
    case DiagnosticCode::DuplicateSlicePosition:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic",
                                     "duplicate slice position at {position} mm along the normal");
    case DiagnosticCode::UnevenSliceSpacing:
      return DIAPHANE_TRANSLATE_NOOP(
          "Diagnostic",
          "slice spacing varies from {min} to {max} mm; slices are placed at their true positions");
    case DiagnosticCode::MissingSlices:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic",
                                     "{count} slice(s) appear to be missing near {position} mm");
    case DiagnosticCode::GantryTilt:
      return DIAPHANE_TRANSLATE_NOOP(
          "Diagnostic", "gantry tilt of {degrees} degrees; the sheared geometry is kept");
    case DiagnosticCode::SeriesSplit:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "series split by geometry: {reason}");
    case DiagnosticCode::FileSkipped:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "file skipped: {reason}");
    case DiagnosticCode::ValuesClamped:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic",
                                     "{count} voxel value(s) outside the int16 range were clamped");
    case DiagnosticCode::DicomdirFallback:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic",
                                     "DICOMDIR unusable, folder scanned instead: {reason}");
    case DiagnosticCode::CharacterSetConverted:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "character set: {reason}");
    case DiagnosticCode::MultipleSeries:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "{count} series found; using {chosen}");
    case DiagnosticCode::GeometryMismatch:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "geometry mismatch: {reason}");
    case DiagnosticCode::MeshEmpty:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "mesh has no triangles");
    case DiagnosticCode::MeshNormalsComputed:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "normals were missing and have been computed");
    case DiagnosticCode::MeshCoordinateSystem:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "coordinates: {reason}");
    case DiagnosticCode::MeshUnits: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "units: {reason}");
    case DiagnosticCode::SegmentEmpty:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "segment '{name}' is empty");
    case DiagnosticCode::CaseFileInvalid:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "invalid case file: {reason}");
    case DiagnosticCode::CaseFolderAmbiguous:
      return DIAPHANE_TRANSLATE_NOOP(
          "Diagnostic", "the folder holds {count} case files ({files}); open one of them");
    case DiagnosticCode::WriteFailed:
      return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "cannot write: {reason}");
    case DiagnosticCode::Cancelled: return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "cancelled");
  }
  return DIAPHANE_TRANSLATE_NOOP("Diagnostic", "problem");
}

// True when the template's placeholders are the code's parameter names, in their order.
constexpr bool placeholdersMatch(DiagnosticCode code) {
  const std::string_view text = englishTemplate(code);
  const DiagnosticParameterNames expected = parameterNames(code);
  std::size_t found = 0;
  for (std::size_t open = text.find('{'); open != std::string_view::npos;
       open = text.find('{', open + 1)) {
    const std::size_t close = text.find('}', open);
    if (close == std::string_view::npos) return false;
    const std::string_view name = text.substr(open + 1, close - open - 1);
    bool repeated = false;
    for (std::size_t k = 0; k < found; ++k) repeated = repeated || expected[k] == name;
    if (repeated) continue;
    if (found >= expected.count || expected[found] != name) return false;
    ++found;
  }
  return found == expected.count;
}

constexpr bool everyTemplateMatches() {
  for (const DiagnosticCode code : kAllDiagnosticCodes) {
    if (!placeholdersMatch(code)) return false;
  }
  return true;
}

static_assert(everyTemplateMatches(),
              "a message template's {placeholders} differ from its code's parameterNames");

}  // namespace

const char* messageTemplate(DiagnosticCode code) { return englishTemplate(code); }

std::vector<std::string> templatePlaceholders(std::string_view text) {
  std::vector<std::string> names;
  for (std::size_t open = text.find('{'); open != std::string_view::npos;
       open = text.find('{', open + 1)) {
    const std::size_t close = text.find('}', open);
    if (close == std::string_view::npos) break;
    std::string name(text.substr(open + 1, close - open - 1));
    if (std::find(names.begin(), names.end(), name) == names.end())
      names.push_back(std::move(name));
  }
  return names;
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

std::string problemText(const Diagnostic& diagnostic) {
  return fillTemplate(messageTemplate(diagnostic.code), diagnostic);
}

std::string describe(const Diagnostic& diagnostic) {
  std::string text = severityName(diagnostic.severity);
  text += ": ";
  if (!diagnostic.file.empty()) text += diagnostic.file + ": ";
  return text + problemText(diagnostic);
}

}  // namespace diaphane
