#pragma once
// A structured message from core: a code plus named parameters. Core never formats text for
// the user; the UI translates the code, and describe() gives the English text for the CLI.
#include <string>
#include <utility>
#include <vector>

namespace diaphane {

enum class Severity { Info, Warning, Error };

enum class DiagnosticCode {
  FileNotFound,
  FileUnreadable,
  UnknownFormat,
  Truncated,
  Malformed,
  SizeOverBudget,
  SizeMismatch,
  UnsupportedTransferSyntax,
  UnsupportedPixelData,
  DecodeFailed,
  DecompressionLimit,
  NoImageSeries,
  DuplicateSlicePosition,
  UnevenSliceSpacing,
  MissingSlices,
  GantryTilt,
  SeriesSplit,
  FileSkipped,
  ValuesClamped,
  DicomdirFallback,
  CharacterSetConverted,
  MultipleSeries,
  GeometryMismatch,
  MeshEmpty,
  MeshNormalsComputed,
  MeshCoordinateSystem,
  MeshUnits,
  SegmentEmpty,
  CaseFileInvalid,
  WriteFailed,
  Cancelled,
};

struct Diagnostic {
  Severity severity = Severity::Error;
  DiagnosticCode code = DiagnosticCode::Malformed;
  std::string file;
  std::vector<std::pair<std::string, std::string>> params;

  // Value of a named parameter, or "" when absent.
  [[nodiscard]] std::string param(const std::string& name) const;
};

// The English text of a diagnostic, naming the file and the problem.
[[nodiscard]] std::string describe(const Diagnostic& diagnostic);
[[nodiscard]] const char* codeName(DiagnosticCode code);
// The English message template: each {name} is filled from the parameter of that name; the UI
// translates the template before filling it.
[[nodiscard]] const char* messageTemplate(DiagnosticCode code);
// Replaces each {name} in `text` by the diagnostic's parameter of that name.
[[nodiscard]] std::string fillTemplate(const std::string& text, const Diagnostic& diagnostic);
[[nodiscard]] const char* severityName(Severity severity);

}  // namespace diaphane
