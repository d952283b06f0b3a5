#pragma once
// Readers for the fields of Diaphane's own small JSON files (the case file, camera files). They
// check the type and finiteness of each value and throw FieldError naming the key path; the
// format's reader turns that into a LoadError naming its file, so one helper serves every format
// and every message says which key is wrong. Internal to core/io: no public header includes it.
#include <cstdint>
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "model/Diagnostic.h"

namespace diaphane::jsonfields {

using nlohmann::json;

class FieldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws FieldError("\"where\" problem").
[[noreturn]] void fail(const std::string& where, const std::string& problem);

void requireObject(const json& value, const std::string& where);
[[nodiscard]] bool boolean(const json& value, const std::string& where);
[[nodiscard]] std::string text(const json& value, const std::string& where);
[[nodiscard]] double finiteNumber(const json& value, const std::string& where);
// A finite number that fits a float (a larger one would make the narrowing undefined).
[[nodiscard]] float finiteFloat(const json& value, const std::string& where);
[[nodiscard]] glm::dvec3 vector3(const json& value, const std::string& where);

// Sets `field` from `object[key]` when the key is there, so a missing key keeps the default.
template <typename T, typename Reader>
void readIfPresent(const json& object, const char* key, const std::string& where, T& field,
                   Reader read) {
  const auto found = object.find(key);
  if (found != object.end()) field = read(*found, where + "." + key);
}

// The shortest decimal that reads back to the same float (0.03, not 0.029999999329447746), so
// the files stay readable by people; the byte round trip still holds.
[[nodiscard]] json floatToJson(float value);
[[nodiscard]] json vector3ToJson(const glm::dvec3& value);

// The whole file, refused before reading when it is over `maxBytes`: LoadError(FileNotFound),
// LoadError(FileUnreadable), or LoadError(tooLargeCode) naming the file.
[[nodiscard]] std::string readBoundedText(const std::string& path, std::uint64_t maxBytes,
                                          ReasonCode tooLargeCode);

}  // namespace diaphane::jsonfields
