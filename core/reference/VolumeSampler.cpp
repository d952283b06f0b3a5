#include "reference/VolumeSampler.h"

#include <algorithm>
#include <cmath>

namespace diaphane::reference {

VolumeSampler::VolumeSampler(const Volume& volume)
    : volume_(volume),
      dimensions_(volume.dimensions()),
      // f(p) = F(M^-1 p), so grad_p f = (M^-1)^T grad_index F.
      indexGradientToPatient_(glm::transpose(glm::dmat3(volume.patientToIndex()))) {}

double VolumeSampler::voxel(int i, int j, int k) const {
  return volume_.at(std::clamp(i, 0, dimensions_.x - 1), std::clamp(j, 0, dimensions_.y - 1),
                    std::clamp(k, 0, dimensions_.z - 1));
}

double VolumeSampler::value(const glm::dvec3& index) const {
  const glm::dvec3 clamped = glm::clamp(index, glm::dvec3(0.0), glm::dvec3(dimensions_ - 1));
  const glm::dvec3 base = glm::floor(clamped);
  const glm::dvec3 f = clamped - base;
  const int i = static_cast<int>(base.x);
  const int j = static_cast<int>(base.y);
  const int k = static_cast<int>(base.z);
  const auto lerp = [](double a, double b, double t) { return a + (b - a) * t; };
  const double c00 = lerp(voxel(i, j, k), voxel(i + 1, j, k), f.x);
  const double c10 = lerp(voxel(i, j + 1, k), voxel(i + 1, j + 1, k), f.x);
  const double c01 = lerp(voxel(i, j, k + 1), voxel(i + 1, j, k + 1), f.x);
  const double c11 = lerp(voxel(i, j + 1, k + 1), voxel(i + 1, j + 1, k + 1), f.x);
  return lerp(lerp(c00, c10, f.y), lerp(c01, c11, f.y), f.z);
}

glm::dvec3 VolumeSampler::patientGradient(const glm::dvec3& index) const {
  glm::dvec3 gradient;
  for (int axis = 0; axis < 3; ++axis) {
    glm::dvec3 step(0.0);
    step[axis] = 1.0;
    gradient[axis] = 0.5 * (value(index + step) - value(index - step));
  }
  return indexGradientToPatient_ * gradient;
}

}  // namespace diaphane::reference
