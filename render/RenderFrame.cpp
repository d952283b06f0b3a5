#include "render/RenderFrame.h"

#include "render/ShaderProgram.h"

namespace diaphane::render {

void RenderFrame::applyTo(ShaderProgram& program) const {
  const RegionOfInterest& roi = state.roi;
  program.set("uViewProjection", viewProjection);
  program.set("uInverseViewProjection", inverseViewProjection);
  program.set("uViewport", glm::vec2(size));
  program.set("uRoiEnabled", roi.enabled);
  program.set("uRoiIsSphere", roi.shape == RoiShape::Sphere);
  program.set("uPatientToRoi", glm::mat4(roi.patientToUnit()));
  program.set("uClipMeshes", roi.enabled && roi.clipMeshes);
}

}  // namespace diaphane::render
