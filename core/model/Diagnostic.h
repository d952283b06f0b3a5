#pragma once
// A structured message from core: a code plus named parameters. Core never formats text for
// the user; the UI translates the code, and describe() gives the English text for the CLI.
//
// Each code has a fixed list of parameter names (parameterNames), the {name} placeholders of
// its template in the order they first appear there. Diagnostic::of is the only way to make a
// diagnostic with values, and it takes exactly those names in that order, checked at compile
// time: a name the template lacks, a missing one or an extra one does not build.
#include <array>
#include <cstddef>
#include <string>
#include <string_view>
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
  SeriesNotFound,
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
  CaseFolderAmbiguous,
  WriteFailed,
  Cancelled,
};

// Every code, for tests and tables that must cover them all.
inline constexpr std::array kAllDiagnosticCodes{DiagnosticCode::FileNotFound,
                                                DiagnosticCode::FileUnreadable,
                                                DiagnosticCode::UnknownFormat,
                                                DiagnosticCode::Truncated,
                                                DiagnosticCode::Malformed,
                                                DiagnosticCode::SizeOverBudget,
                                                DiagnosticCode::SizeMismatch,
                                                DiagnosticCode::UnsupportedTransferSyntax,
                                                DiagnosticCode::UnsupportedPixelData,
                                                DiagnosticCode::DecodeFailed,
                                                DiagnosticCode::DecompressionLimit,
                                                DiagnosticCode::NoImageSeries,
                                                DiagnosticCode::SeriesNotFound,
                                                DiagnosticCode::DuplicateSlicePosition,
                                                DiagnosticCode::UnevenSliceSpacing,
                                                DiagnosticCode::MissingSlices,
                                                DiagnosticCode::GantryTilt,
                                                DiagnosticCode::SeriesSplit,
                                                DiagnosticCode::FileSkipped,
                                                DiagnosticCode::ValuesClamped,
                                                DiagnosticCode::DicomdirFallback,
                                                DiagnosticCode::CharacterSetConverted,
                                                DiagnosticCode::MultipleSeries,
                                                DiagnosticCode::GeometryMismatch,
                                                DiagnosticCode::MeshEmpty,
                                                DiagnosticCode::MeshNormalsComputed,
                                                DiagnosticCode::MeshCoordinateSystem,
                                                DiagnosticCode::MeshUnits,
                                                DiagnosticCode::SegmentEmpty,
                                                DiagnosticCode::CaseFileInvalid,
                                                DiagnosticCode::CaseFolderAmbiguous,
                                                DiagnosticCode::WriteFailed,
                                                DiagnosticCode::Cancelled};
static_assert(kAllDiagnosticCodes.size() == static_cast<std::size_t>(DiagnosticCode::Cancelled) + 1,
              "kAllDiagnosticCodes must list every DiagnosticCode");

// The names a code's template fills, in the order they first appear in it.
struct DiagnosticParameterNames {
  std::array<std::string_view, 3> names{};
  std::size_t count = 0;

  [[nodiscard]] constexpr std::string_view operator[](std::size_t index) const {
    return names[index];
  }
};

[[nodiscard]] constexpr DiagnosticParameterNames parameterNames(DiagnosticCode code) {
  using Names = DiagnosticParameterNames;
  constexpr Names none{};
  constexpr Names reason{{"reason"}, 1};
  switch (code) {
    case DiagnosticCode::FileNotFound:
    case DiagnosticCode::UnknownFormat:
    case DiagnosticCode::NoImageSeries:
    case DiagnosticCode::MeshEmpty:
    case DiagnosticCode::MeshNormalsComputed:
    case DiagnosticCode::Cancelled: return none;
    case DiagnosticCode::FileUnreadable:
    case DiagnosticCode::Malformed:
    case DiagnosticCode::SizeMismatch:
    case DiagnosticCode::UnsupportedPixelData:
    case DiagnosticCode::DecodeFailed:
    case DiagnosticCode::DecompressionLimit:
    case DiagnosticCode::SeriesSplit:
    case DiagnosticCode::FileSkipped:
    case DiagnosticCode::DicomdirFallback:
    case DiagnosticCode::CharacterSetConverted:
    case DiagnosticCode::GeometryMismatch:
    case DiagnosticCode::MeshCoordinateSystem:
    case DiagnosticCode::MeshUnits:
    case DiagnosticCode::CaseFileInvalid:
    case DiagnosticCode::WriteFailed: return reason;
    case DiagnosticCode::Truncated: return Names{{"what", "expected", "actual"}, 3};
    case DiagnosticCode::SizeOverBudget: return Names{{"what", "size", "limit"}, 3};
    case DiagnosticCode::UnsupportedTransferSyntax: return Names{{"uid", "name"}, 2};
    case DiagnosticCode::DuplicateSlicePosition: return Names{{"position"}, 1};
    case DiagnosticCode::UnevenSliceSpacing: return Names{{"min", "max"}, 2};
    case DiagnosticCode::MissingSlices: return Names{{"count", "position"}, 2};
    case DiagnosticCode::GantryTilt: return Names{{"degrees"}, 1};
    case DiagnosticCode::ValuesClamped: return Names{{"count"}, 1};
    case DiagnosticCode::MultipleSeries: return Names{{"count", "chosen"}, 2};
    case DiagnosticCode::SeriesNotFound: return Names{{"series", "count"}, 2};
    case DiagnosticCode::SegmentEmpty: return Names{{"name"}, 1};
    case DiagnosticCode::CaseFolderAmbiguous: return Names{{"count", "files"}, 2};
  }
  return none;
}

namespace detail {
// Never defined as constexpr: reaching it during constant evaluation is the compile error that
// names the mistake.
void diagnosticParameterNameIsNotTheOneThisCodeTakesHere();
}  // namespace detail

// The name of the parameter at `Index` of `Code`, checked when the call site compiles.
template <DiagnosticCode Code, std::size_t Index>
struct DiagnosticParameterName {
  template <std::size_t N>
  consteval DiagnosticParameterName(const char (&name)[N])  // NOLINT: implicit on purpose
      : value(name, N - 1) {
    check();
  }
  // A name from a constant (parameterNames itself, when a test makes every code).
  consteval explicit DiagnosticParameterName(std::string_view name) : value(name) { check(); }

  std::string_view value;

 private:
  consteval void check() const {
    if (Index >= parameterNames(Code).count || value != parameterNames(Code)[Index]) {
      detail::diagnosticParameterNameIsNotTheOneThisCodeTakesHere();
    }
  }
};

template <DiagnosticCode Code, std::size_t Index>
struct DiagnosticParameter {
  DiagnosticParameterName<Code, Index> name;
  std::string value;
};

// A code whose only parameter is {reason}, for functions that let the caller choose which such
// code their errors carry; checked when the call site compiles.
class ReasonCode {
 public:
  consteval ReasonCode(DiagnosticCode code) : code_(code) {  // NOLINT: implicit on purpose
    if (parameterNames(code).count != 1 || parameterNames(code)[0] != "reason") {
      detail::diagnosticParameterNameIsNotTheOneThisCodeTakesHere();
    }
  }
  [[nodiscard]] constexpr DiagnosticCode code() const { return code_; }

 private:
  DiagnosticCode code_;
};

struct Diagnostic {
  using Parameters = std::vector<std::pair<std::string, std::string>>;

  Severity severity = Severity::Error;
  DiagnosticCode code = DiagnosticCode::Malformed;
  std::string file;
  Parameters params;

  // An empty diagnostic, for containers and Qt's queued signals; give it values with of().
  Diagnostic() = default;

  // An error (Diagnostics::warn and inform lower the severity) about `file`, with exactly the
  // parameters the code's template names, in its order:
  //   Diagnostic::of<DiagnosticCode::GantryTilt>(path, {"degrees", "15"})
  template <DiagnosticCode Code>
  requires(parameterNames(Code).count == 0) [[nodiscard]] static Diagnostic of(std::string path) {
    return Diagnostic(Code, std::move(path), {});
  }
  template <DiagnosticCode Code>
  requires(parameterNames(Code).count == 1) [[nodiscard]] static Diagnostic
      of(std::string path, DiagnosticParameter<Code, 0> first) {
    return Diagnostic(Code, std::move(path), {entry(std::move(first))});
  }
  template <DiagnosticCode Code>
  requires(parameterNames(Code).count == 2) [[nodiscard]] static Diagnostic
      of(std::string path, DiagnosticParameter<Code, 0> first,
         DiagnosticParameter<Code, 1> second) {
    return Diagnostic(Code, std::move(path), {entry(std::move(first)), entry(std::move(second))});
  }
  template <DiagnosticCode Code>
  requires(parameterNames(Code).count == 3) [[nodiscard]] static Diagnostic
      of(std::string path, DiagnosticParameter<Code, 0> first, DiagnosticParameter<Code, 1> second,
         DiagnosticParameter<Code, 2> third) {
    return Diagnostic(Code, std::move(path),
                      {entry(std::move(first)), entry(std::move(second)), entry(std::move(third))});
  }
  // An error with a {reason} code chosen at run time among those ReasonCode accepts.
  [[nodiscard]] static Diagnostic withReason(ReasonCode reasonCode, std::string path,
                                             std::string reason);

  // Value of a named parameter, or "" when absent.
  [[nodiscard]] std::string param(const std::string& name) const;

 private:
  Diagnostic(DiagnosticCode madeCode, std::string path, Parameters values);

  template <DiagnosticCode Code, std::size_t Index>
  static std::pair<std::string, std::string> entry(DiagnosticParameter<Code, Index> parameter) {
    return {std::string(parameter.name.value), std::move(parameter.value)};
  }
};

// The English text of a diagnostic, naming the file and the problem.
[[nodiscard]] std::string describe(const Diagnostic& diagnostic);
// The English text of the problem alone, without severity and file.
[[nodiscard]] std::string problemText(const Diagnostic& diagnostic);
[[nodiscard]] const char* codeName(DiagnosticCode code);
// The English message template: each {name} is filled from the parameter of that name; the UI
// translates the template before filling it.
[[nodiscard]] const char* messageTemplate(DiagnosticCode code);
// The {name} placeholders of a template, in the order they first appear, each once.
[[nodiscard]] std::vector<std::string> templatePlaceholders(std::string_view text);
// Replaces each {name} in `text` by the diagnostic's parameter of that name.
[[nodiscard]] std::string fillTemplate(const std::string& text, const Diagnostic& diagnostic);
[[nodiscard]] const char* severityName(Severity severity);

}  // namespace diaphane
