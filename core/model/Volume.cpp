#include "model/Volume.h"

#include <algorithm>
#include <stdexcept>

namespace diaphane {

Volume::Volume(glm::ivec3 dimensions, const glm::dmat4& indexToPatient,
               std::vector<std::int16_t> voxels)
    : dimensions_(dimensions), indexToPatient_(indexToPatient), voxels_(std::move(voxels)) {
  const auto expected = static_cast<std::size_t>(dimensions.x) *
                        static_cast<std::size_t>(dimensions.y) *
                        static_cast<std::size_t>(dimensions.z);
  if (dimensions.x < 0 || dimensions.y < 0 || dimensions.z < 0 || voxels_.size() != expected) {
    throw std::invalid_argument("Volume: voxel count does not match dimensions");
  }
}

glm::dvec3 Volume::spacing() const {
  return {glm::length(glm::dvec3(indexToPatient_[0])), glm::length(glm::dvec3(indexToPatient_[1])),
          glm::length(glm::dvec3(indexToPatient_[2]))};
}

glm::dvec3 Volume::toPatient(const glm::dvec3& index) const {
  return glm::dvec3(indexToPatient_ * glm::dvec4(index, 1.0));
}

std::int16_t Volume::at(int i, int j, int k) const {
  const auto nx = static_cast<std::size_t>(dimensions_.x);
  const auto ny = static_cast<std::size_t>(dimensions_.y);
  return voxels_[static_cast<std::size_t>(i) +
                 nx * (static_cast<std::size_t>(j) + ny * static_cast<std::size_t>(k))];
}

std::pair<std::int16_t, std::int16_t> Volume::valueRange() const {
  if (voxels_.empty()) return {0, 0};
  const auto [lo, hi] = std::minmax_element(voxels_.begin(), voxels_.end());
  return {*lo, *hi};
}

}  // namespace diaphane
