#pragma once
// Trilinear reconstruction of the volume in double precision, with the texture's clamp-to-edge
// behaviour: an index outside [0, n - 1] reads the nearest edge voxel, as a GL_CLAMP_TO_EDGE
// texture sampled at (index + 0.5) / n does.
#include <glm/glm.hpp>

#include "model/Volume.h"

namespace diaphane::reference {

class VolumeSampler {
 public:
  explicit VolumeSampler(const Volume& volume);

  [[nodiscard]] double value(const glm::dvec3& index) const;
  // The gradient in HU per millimetre in patient space, from central differences one voxel
  // apart in index space (the shader takes the same six samples).
  [[nodiscard]] glm::dvec3 patientGradient(const glm::dvec3& index) const;

 private:
  [[nodiscard]] double voxel(int i, int j, int k) const;

  const Volume& volume_;
  glm::ivec3 dimensions_;
  glm::dmat3 indexGradientToPatient_;
};

}  // namespace diaphane::reference
