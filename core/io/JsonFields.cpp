#include "io/JsonFields.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "model/LoadError.h"
#include "util/ByteSize.h"

namespace diaphane::jsonfields {

namespace fs = std::filesystem;

void fail(const std::string& where, const std::string& problem) {
  throw FieldError("\"" + where + "\" " + problem);
}

void requireObject(const json& value, const std::string& where) {
  if (!value.is_object()) fail(where, "must be an object");
}

bool boolean(const json& value, const std::string& where) {
  if (!value.is_boolean()) fail(where, "must be true or false");
  return value.get<bool>();
}

std::string text(const json& value, const std::string& where) {
  if (!value.is_string()) fail(where, "must be a string");
  return value.get<std::string>();
}

double finiteNumber(const json& value, const std::string& where) {
  if (!value.is_number()) fail(where, "must be a number");
  const double number = value.get<double>();
  // The parser refuses overflowing literals, but a document built in code may hold anything.
  if (!std::isfinite(number)) fail(where, "must be a finite number");
  return number;
}

float finiteFloat(const json& value, const std::string& where) {
  const double number = finiteNumber(value, where);
  if (std::abs(number) > static_cast<double>(std::numeric_limits<float>::max())) {
    fail(where, "must be a finite number within the range of a float");
  }
  return static_cast<float>(number);
}

glm::dvec3 vector3(const json& value, const std::string& where) {
  if (!value.is_array() || value.size() != 3) fail(where, "must be [x, y, z]");
  glm::dvec3 result(0.0);
  for (glm::length_t i = 0; i < 3; ++i) {
    const auto index = static_cast<std::size_t>(i);
    result[i] = finiteNumber(value.at(index), where + "[" + std::to_string(index) + "]");
  }
  return result;
}

json floatToJson(float value) {
  char buffer[64];
  const auto printed = std::to_chars(buffer, buffer + sizeof buffer, value);
  double shortest = 0.0;
  const auto parsed = std::from_chars(buffer, printed.ptr, shortest);
  // Going through a double rounds twice; in the rare case where that lands on the other float,
  // the exact value of the float is written instead.
  const bool exact = printed.ec == std::errc() && parsed.ec == std::errc() &&
                     static_cast<float>(shortest) == value;
  return exact ? shortest : static_cast<double>(value);
}

json vector3ToJson(const glm::dvec3& value) { return json::array({value.x, value.y, value.z}); }

std::string readBoundedText(const std::string& path, std::uint64_t maxBytes,
                            ReasonCode tooLargeCode) {
  std::error_code error;
  if (!fs::is_regular_file(path, error))
    throw LoadError(Diagnostic::of<DiagnosticCode::FileNotFound>(path));
  const auto size = fs::file_size(path, error);
  if (error)
    throw LoadError(
        Diagnostic::of<DiagnosticCode::FileUnreadable>(path, {"reason", error.message()}));
  if (size > maxBytes) {
    throw LoadError(
        Diagnostic::withReason(tooLargeCode, path, "the file is over " + ByteSize::text(maxBytes)));
  }
  std::ifstream stream(path, std::ios::binary);
  if (!stream)
    throw LoadError(
        Diagnostic::of<DiagnosticCode::FileUnreadable>(path, {"reason", "cannot open"}));
  std::ostringstream contents;
  contents << stream.rdbuf();
  return contents.str();
}

}  // namespace diaphane::jsonfields
