#pragma once
// The largest absolute difference between the components of two vectors.
#include <algorithm>
#include <glm/glm.hpp>

namespace diaphane::test {

inline double largestDifference(const glm::dvec4& a, const glm::dvec4& b) {
  const glm::dvec4 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z, d.w});
}

inline double largestDifference(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z});
}

}  // namespace diaphane::test
