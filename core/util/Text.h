#pragma once
// Small string helpers shared by the text-header parsers (NRRD, MetaImage, segmentation names).
#include <algorithm>
#include <cctype>
#include <string>

namespace diaphane::text {

// Without leading and trailing spaces, tabs and carriage returns.
inline std::string trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return {};
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

// ASCII lower case; header keys and file names are compared case-insensitively.
inline std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

}  // namespace diaphane::text
