#pragma once
// The two eyes of a stereo pair made from a mono camera: parallel cameras `interpupillaryMm`
// apart along the camera's right axis, each with an off-axis (asymmetric) frustum so that both
// frusta meet on the focal plane, which therefore has zero parallax. Parallel axes and shifted
// frusta give no vertical parallax, unlike cameras turned in toward the focal point. Each eye is
// an ordinary view and projection, so the renderer draws it exactly as it draws a mono view,
// transparency included. With an interpupillary distance of 0 both eyes are the mono camera.
#include <glm/glm.hpp>

#include "model/Camera.h"
#include "model/Mesh.h"

namespace diaphane {

enum class Eye { Left, Right };

struct EyeView {
  glm::dvec3 position{0.0};
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
};

class StereoRig {
 public:
  // A typical adult interpupillary distance.
  static constexpr double kDefaultInterpupillaryMm = 63.0;

  // `aspect` is the eye's own viewport (width / height); `scene` fits the clip planes as
  // Camera::projection does.
  static EyeView eye(const Camera& camera, Eye eye, double interpupillaryMm, double aspect,
                     const Bounds& scene);
};

}  // namespace diaphane
