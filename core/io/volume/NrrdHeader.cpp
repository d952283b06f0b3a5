#include "io/volume/NrrdHeader.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <sstream>

#include "model/LoadError.h"
#include "util/Text.h"

namespace diaphane {
namespace {

using text::lower;
using text::trim;

std::string unescape(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '\\' && i + 1 < s.size()) {
      ++i;
      out += s[i] == 'n' ? '\n' : s[i];
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

NrrdHeader NrrdHeader::parse(const std::string& text, const std::string& file,
                             bool textIsWholeFile) {
  if (text.rfind("NRRD000", 0) != 0) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::Malformed>(file, {"reason", "no NRRD000 magic"}));
  }
  NrrdHeader header;
  std::size_t position = text.find('\n');
  if (position == std::string::npos) {
    throw LoadError(
        Diagnostic::of<DiagnosticCode::Malformed>(file, {"reason", "header has no line end"}));
  }
  ++position;
  while (true) {
    const std::size_t end = text.find('\n', position);
    if (end == std::string::npos) {
      if (!textIsWholeFile) {
        throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
            file, {"reason", "header too long or without the empty line before the data"}));
      }
      const std::string last = trim(text.substr(position));
      if (last.empty()) break;
      // The final line of an .nhdr without a newline: parse it below, then stop.
    }
    const std::string rawLine =
        text.substr(position, end == std::string::npos ? std::string::npos : end - position);
    const std::string line = trim(rawLine);
    if (end != std::string::npos) position = end + 1;
    if (line.empty()) {
      header.dataOffset_ = position;
      break;
    }
    if (line[0] != '#') {
      const auto kv = line.find(":=");
      const auto colon = line.find(": ");
      if (kv != std::string::npos && (colon == std::string::npos || kv < colon)) {
        header.keyValues_.emplace_back(line.substr(0, kv), unescape(line.substr(kv + 2)));
      } else if (colon != std::string::npos) {
        header.fields_[lower(trim(line.substr(0, colon)))] = trim(line.substr(colon + 2));
      } else if (line.back() == ':') {
        header.fields_[lower(trim(line.substr(0, line.size() - 1)))] = "";
      } else {
        throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
            file, {"reason", "header line without ': ' or ':='"}));
      }
    }
    if (end == std::string::npos) break;
  }
  return header;
}

bool NrrdHeader::has(const std::string& name) const { return fields_.count(name) > 0; }

std::string NrrdHeader::field(const std::string& name) const {
  const auto it = fields_.find(name);
  return it == fields_.end() ? std::string() : it->second;
}

std::optional<std::string> NrrdHeader::value(const std::string& key) const {
  for (const auto& [k, v] : keyValues_) {
    if (k == key) return v;
  }
  return std::nullopt;
}

std::vector<std::optional<std::vector<double>>> NrrdHeader::parseVectors(const std::string& value,
                                                                         const std::string& file) {
  std::vector<std::optional<std::vector<double>>> result;
  std::size_t i = 0;
  while (i < value.size()) {
    if (std::isspace(static_cast<unsigned char>(value[i])) != 0) {
      ++i;
      continue;
    }
    if (value[i] == '(') {
      const std::size_t close = value.find(')', i);
      if (close == std::string::npos) {
        throw LoadError(
            Diagnostic::of<DiagnosticCode::Malformed>(file, {"reason", "vector without ')'"}));
      }
      std::vector<double> components;
      std::string inner = value.substr(i + 1, close - i - 1);
      std::replace(inner.begin(), inner.end(), ',', ' ');
      std::istringstream stream(inner);
      std::string word;
      while (stream >> word) {
        char* endPtr = nullptr;
        const double number = std::strtod(word.c_str(), &endPtr);
        if (endPtr == word.c_str() || *endPtr != '\0') {
          throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
              file, {"reason", "bad number '" + word + "' in vector"}));
        }
        components.push_back(number);
      }
      result.emplace_back(std::move(components));
      i = close + 1;
    } else {
      std::size_t j = i;
      while (j < value.size() && std::isspace(static_cast<unsigned char>(value[j])) == 0) ++j;
      const std::string word = lower(value.substr(i, j - i));
      if (word != "none") {
        throw LoadError(Diagnostic::of<DiagnosticCode::Malformed>(
            file, {"reason", "expected a vector or 'none', found '" + word + "'"}));
      }
      result.emplace_back(std::nullopt);
      i = j;
    }
  }
  return result;
}

std::vector<std::string> NrrdHeader::words(const std::string& value) {
  std::vector<std::string> result;
  std::istringstream stream(value);
  std::string word;
  while (stream >> word) result.push_back(word);
  return result;
}

}  // namespace diaphane
