#pragma once
// What a label value of a segmentation means: its name and, when the file or a terminology says,
// its display colour and code. Readers of .seg.nrrd and terminology tables produce these.
#include <glm/glm.hpp>
#include <string>

namespace diaphane {

struct LabelDescription {
  int value = 0;
  std::string name;
  glm::vec3 color{0.8F, 0.8F, 0.8F};  // 0..1
  bool hasColor = false;
  std::string terminologyCode;  // e.g. "SCT:78961009", empty when unknown
  bool operator==(const LabelDescription&) const = default;
};

}  // namespace diaphane
