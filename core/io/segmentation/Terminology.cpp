#include "io/segmentation/Terminology.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "io/segmentation/TotalSegmentatorTerminology.h"

namespace diaphane {

namespace {

// The table's spelling: lower case with underscores.
std::string canonicalName(const std::string& name) {
  std::string result;
  result.reserve(name.size());
  for (const char c : name) {
    result += c == ' ' ? '_' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return result;
}

// The table is sorted case-sensitively ("vertebrae_C1"); lookups ignore case, through an index of
// canonical names built once (thread-safe static initialisation).
const TerminologyRecord* findRecord(const std::string& structureName) {
  static const std::vector<std::pair<std::string, const TerminologyRecord*>> index = [] {
    std::vector<std::pair<std::string, const TerminologyRecord*>> entries;
    for (const auto& record : TotalSegmentatorTerminology::records())
      entries.emplace_back(canonicalName(record.name), &record);
    std::sort(entries.begin(), entries.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    return entries;
  }();
  const std::string key = canonicalName(structureName);
  const auto it =
      std::lower_bound(index.begin(), index.end(), key,
                       [](const auto& entry, const std::string& k) { return entry.first < k; });
  return it != index.end() && it->first == key ? it->second : nullptr;
}

// HSV with full value and a saturation that stays readable on dark and light backgrounds.
glm::vec3 hsvToRgb(double hue, double saturation, double value) {
  const double h = std::fmod(hue, 1.0) * 6.0;
  const double c = value * saturation;
  const double x = c * (1.0 - std::abs(std::fmod(h, 2.0) - 1.0));
  const double m = value - c;
  glm::dvec3 rgb(0.0);
  switch (static_cast<int>(h)) {
    case 0: rgb = {c, x, 0.0}; break;
    case 1: rgb = {x, c, 0.0}; break;
    case 2: rgb = {0.0, c, x}; break;
    case 3: rgb = {0.0, x, c}; break;
    case 4: rgb = {x, 0.0, c}; break;
    default: rgb = {c, 0.0, x}; break;
  }
  return glm::vec3(rgb + m);
}

}  // namespace

std::string Terminology::totalSegmentatorName(int value) {
  const auto& labels = TotalSegmentatorTerminology::labels();
  const auto it =
      std::lower_bound(labels.begin(), labels.end(), value,
                       [](const TotalSegmentatorLabel& l, int v) { return l.value < v; });
  return it != labels.end() && it->value == value ? it->name : "";
}

int Terminology::totalSegmentatorMaxValue() {
  return TotalSegmentatorTerminology::labels().back().value;
}

std::optional<glm::vec3> Terminology::recommendedColor(const std::string& structureName) {
  const TerminologyRecord* record = findRecord(structureName);
  if (record == nullptr || !record->hasColor) return std::nullopt;
  return glm::vec3(static_cast<float>(record->red), static_cast<float>(record->green),
                   static_cast<float>(record->blue)) /
         255.0F;
}

LabelDescription Terminology::describe(const std::string& structureName, int value) {
  LabelDescription description;
  description.value = value;
  description.name = displayName(structureName);
  const TerminologyRecord* record = findRecord(structureName);
  if (record != nullptr) description.terminologyCode = record->typeCode;
  const auto color = recommendedColor(structureName);
  description.color = color.value_or(fallbackColor(structureName));
  description.hasColor = true;
  return description;
}

std::string Terminology::displayName(const std::string& structureName) {
  std::string result = structureName;
  std::replace(result.begin(), result.end(), '_', ' ');
  if (!result.empty())
    result[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(result[0])));
  return result;
}

glm::vec3 Terminology::fallbackColor(const std::string& structureName) {
  // FNV-1a of the canonical name, spread over the hue circle by the golden ratio so that similar
  // names still get distinct hues.
  std::uint32_t hash = 2166136261U;
  for (const char c : canonicalName(structureName)) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 16777619U;
  }
  const double hue = std::fmod(static_cast<double>(hash) * 0.6180339887498949, 1.0);
  const double saturation = 0.45 + 0.25 * static_cast<double>((hash >> 8U) & 0xFFU) / 255.0;
  return hsvToRgb(hue, saturation, 0.9);
}

}  // namespace diaphane
