#pragma once
// Everything the user adjusts, and so everything that can be undone and saved in a case file.
// The renderer and the slice views read it on each frame; it never owns image data.
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/Camera.h"
#include "model/CameraBookmark.h"
#include "model/ColorAdjustment.h"
#include "model/RegionOfInterest.h"
#include "model/TransferFunction.h"

namespace diaphane {

struct Windowing {
  double level = 40.0;   // HU at the centre of the window
  double width = 400.0;  // HU
  bool operator==(const Windowing&) const = default;
};

enum class RenderMode { MeshesOnly, Hybrid, VolumeOnly, MaximumIntensity, DepthComplexity };

struct SegmentAppearance {
  glm::vec3 color{0.8F, 0.8F, 0.8F};
  float opacity = 1.0F;
  bool visible = true;
  bool operator==(const SegmentAppearance&) const = default;
};

struct VisualState {
  Windowing windowing;
  ColorAdjustment colorAdjustment;
  TransferFunction transferFunction = TransferFunction::ctSoftTissue();
  RegionOfInterest roi;
  bool gradientShading = false;  // Blinn-Phong on the volume's gradient
  RenderMode renderMode = RenderMode::Hybrid;
  glm::vec3 background{0.0F};    // sRGB 0..1, behind everything
  std::optional<Camera> camera;  // empty: the anterior view of the whole case
  std::vector<CameraBookmark> cameraBookmarks;
  std::vector<SegmentAppearance> segments;  // one per Case segment, same order
  bool operator==(const VisualState&) const = default;
};

[[nodiscard]] const char* renderModeName(RenderMode mode);
// Whether a mode draws the meshes (meshes, hybrid, depth complexity) and marches the volume
// (hybrid, volume, MIP); both renderers skip what a mode does not need.
[[nodiscard]] bool usesMeshes(RenderMode mode);
[[nodiscard]] bool usesVolume(RenderMode mode);
// Returns false when `name` is not a known mode.
[[nodiscard]] bool parseRenderMode(const std::string& name, RenderMode& mode);

}  // namespace diaphane
