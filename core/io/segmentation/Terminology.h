#pragma once
// What segmentation structure names mean: TotalSegmentator v2 label values -> structure names,
// and structure names -> display name, SNOMED CT code and recommended display colour (from
// SlicerTotalSegmentator's mapping). Everything is compiled in (TotalSegmentatorTerminology.cpp).
// Unknown names still get a readable name and a stable colour of their own.
#include <glm/glm.hpp>
#include <optional>
#include <string>

#include "model/LabelDescription.h"

namespace diaphane {

class Terminology {
 public:
  // TotalSegmentator v2 task "total" structure name of a label value ("liver" for 5), or "".
  static std::string totalSegmentatorName(int value);
  // Largest label value of that task (117).
  static int totalSegmentatorMaxValue();

  // Display name, code and colour for a structure name as TotalSegmentator writes it (also
  // accepted: spaces instead of underscores, any case). `value` is copied into the result.
  static LabelDescription describe(const std::string& structureName, int value = 0);
  // The recommended colour (0..1) when the mapping knows the name and gives one.
  static std::optional<glm::vec3> recommendedColor(const std::string& structureName);

  // "kidney_left" -> "Kidney left".
  static std::string displayName(const std::string& structureName);
  // A stable, well-saturated colour derived from the name, for structures without one.
  static glm::vec3 fallbackColor(const std::string& structureName);
};

}  // namespace diaphane
