#pragma once
// The benchmark's peer: VTK 9.1's vtkGPUVolumeRayCastMapper with dual depth peeling of volumes
// (vtkRenderer::UseDepthPeelingForVolumes), the usual way to show a CT with translucent meshes
// in VTK, matched to our renderer as closely as VTK allows:
// - the volume classification comes from our ClassificationLut (windowing, transfer function
//   and colour adjustment baked in), with the same opacity unit distance and ray step;
// - the meshes get the same colours, opacities and headlight shading terms (SurfaceShading);
// - the camera, its near/far planes, the size and the background are ours.
// What cannot be matched is listed in VtkPeerRenderer.cpp and bench/README.md.
//
// The VTK scene (image data, mapper, one actor per segment, an offscreen render window) is
// built once; render() applies only what changed in the state since the previous frame. VTK
// types stay behind the pimpl, so a caller needs no VTK headers. Needs an X display (GLX).
#include <glm/glm.hpp>
#include <memory>

#include "PeerFrame.h"
#include "model/Camera.h"
#include "model/Case.h"
#include "model/VisualState.h"

namespace diaphane::bench {

class VtkPeerRenderer {
 public:
  // `peels`: vtkRenderer::SetMaximumNumberOfPeels (VTK's default is 4). Keeps a reference to
  // `shownCase`, which must outlive the renderer.
  VtkPeerRenderer(const Case& shownCase, int peels);
  ~VtkPeerRenderer();
  VtkPeerRenderer(const VtkPeerRenderer&) = delete;
  VtkPeerRenderer& operator=(const VtkPeerRenderer&) = delete;

  // Renders `state` seen by `camera` at `size` pixels, with a volume ray step of `stepMm`, in
  // the peer's own GL context, which it makes current (and leaves current).
  // Throws std::invalid_argument for the depth-complexity mode, which VTK does not have.
  [[nodiscard]] PeerFrame render(const VisualState& state, const Camera& camera, glm::ivec2 size,
                                 double stepMm);

  [[nodiscard]] int peels() const;

 private:
  class Scene;
  std::unique_ptr<Scene> scene_;
};

}  // namespace diaphane::bench
