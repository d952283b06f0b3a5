#include <string>

#include "model/VisualState.h"

namespace diaphane {

const char* renderModeName(RenderMode mode) {
  switch (mode) {
    case RenderMode::MeshesOnly: return "meshes";
    case RenderMode::Hybrid: return "hybrid";
    case RenderMode::VolumeOnly: return "volume";
    case RenderMode::MaximumIntensity: return "mip";
    case RenderMode::DepthComplexity: return "depth-complexity";
  }
  return "hybrid";
}

bool usesMeshes(RenderMode mode) {
  return mode == RenderMode::MeshesOnly || mode == RenderMode::Hybrid ||
         mode == RenderMode::DepthComplexity;
}

bool usesVolume(RenderMode mode) {
  return mode == RenderMode::Hybrid || mode == RenderMode::VolumeOnly ||
         mode == RenderMode::MaximumIntensity;
}

bool parseRenderMode(const std::string& name, RenderMode& mode) {
  for (const RenderMode candidate :
       {RenderMode::MeshesOnly, RenderMode::Hybrid, RenderMode::VolumeOnly,
        RenderMode::MaximumIntensity, RenderMode::DepthComplexity}) {
    if (name == renderModeName(candidate)) {
      mode = candidate;
      return true;
    }
  }
  return false;
}

}  // namespace diaphane
