#pragma once
// The text header of a NRRD file (.nrrd with attached data, .nhdr with a detached data file):
// "NRRD000N" magic, "# comments", "field: value" lines (identifiers kept lower-case) and
// "key:=value" pairs (keys case-sensitive, escapes \n and \\ undone), up to the first empty line.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace diaphane {

class NrrdHeader {
 public:
  // Parses the header at the start of `text`; throws LoadError(Malformed) naming `file`.
  // `textIsWholeFile` tells whether `text` holds the whole file (an .nhdr may end without the
  // empty line) or only a prefix (then the empty line must be present).
  static NrrdHeader parse(const std::string& text, const std::string& file, bool textIsWholeFile);

  [[nodiscard]] bool has(const std::string& field) const;
  [[nodiscard]] std::string field(const std::string& field) const;  // "" when absent
  [[nodiscard]] std::optional<std::string> value(const std::string& key) const;
  [[nodiscard]] const std::vector<std::pair<std::string, std::string>>& keyValues() const {
    return keyValues_;
  }
  // Byte offset just after the empty line ending the header; nullopt when there is none.
  [[nodiscard]] std::optional<std::uint64_t> dataOffset() const { return dataOffset_; }

  // Splits "(1,0,0) none (0,1,0)" into vectors; an empty optional stands for "none".
  static std::vector<std::optional<std::vector<double>>> parseVectors(const std::string& value,
                                                                      const std::string& file);
  // Whitespace-separated words.
  static std::vector<std::string> words(const std::string& value);

 private:
  std::map<std::string, std::string> fields_;
  std::vector<std::pair<std::string, std::string>> keyValues_;
  std::optional<std::uint64_t> dataOffset_;
};

}  // namespace diaphane
