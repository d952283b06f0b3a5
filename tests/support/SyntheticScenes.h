#pragma once
// Small scenes whose images are known: the analytic cases of the render tests (a homogeneous
// slab, coloured planes at known depths, nested translucent spheres, meshes in front of and
// behind each other as in the paper's Fig. 1, a mesh crossing the volume boundary, a deep stack
// of planes) and the meshes and volumes they are built from. All in patient LPS millimetres,
// centred on the origin; `frontCamera` looks along +y (from anterior) at them.
#include <functional>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "model/Camera.h"
#include "model/Case.h"

namespace diaphane::test {

// A quad with corners centre ± u ± v, two triangles.
[[nodiscard]] Mesh quadMesh(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& v);
[[nodiscard]] Mesh sphereMesh(const glm::dvec3& centre, double radius, int subdivisions);
// A box of half-size `halfSize`, rotated by `degreesAboutZ`, around `centre`.
[[nodiscard]] Mesh boxMesh(const glm::dvec3& centre, const glm::dvec3& halfSize,
                           double degreesAboutZ);
// dims voxels of `spacing` mm centred on the origin, value(index) per voxel.
[[nodiscard]] std::shared_ptr<Volume> centredVolume(glm::ivec3 dims, double spacing,
                                                    const std::function<int(glm::ivec3)>& value);

void addSegment(Case& scene, const std::string& name, Mesh mesh, const glm::vec3& color,
                float opacity);
// A state with `windowing` and the transfer function of `points`, on.
[[nodiscard]] VisualState stateWithTransferFunction(
    const Windowing& windowing, const std::vector<TransferFunctionPoint>& points);
// A transfer function of one colour and alpha at every HU, over a window of [-1000, 1000].
void useConstantTransferFunction(VisualState& state, const glm::vec3& color, float alpha);

[[nodiscard]] Camera frontCamera(double distance = 300.0);

// 60 x 40 x 60 mm volume of 100 HU (y is the 40 mm depth), constant TF alpha `alpha` per mm.
[[nodiscard]] Case homogeneousSlab(float alpha);
// 60 x 40 x 60 mm volume whose HU rises linearly along y, 10 HU per mm (-200 HU at the first
// voxel centre, y = -19 mm, to 180 HU at the last): trilinear sampling is exact on it. A white
// transfer function whose alpha is a tent `peakAlpha` high over [-halfWidthHu, halfWidthHu]
// and 0 elsewhere, so that the ray crosses a narrow peak between two samples; black background.
[[nodiscard]] Case linearRamp(float peakAlpha, double halfWidthHu);
// Planes at y = -10, 0, 10 (60 mm square), red, green and blue at `opacity`; no volume.
[[nodiscard]] Case colouredPlanes(float opacity);
// Spheres of radius 12, 24, 36 mm inside a volume whose HU rises towards the centre.
[[nodiscard]] Case nestedSpheres();
// Two translucent bars crossing in depth: each is in front of the other on one side.
[[nodiscard]] Case crossingBars();
// A sphere centred on the front face of the volume box.
[[nodiscard]] Case meshThroughVolumeBoundary();
// `count` translucent planes 60 mm square, evenly spaced over y in [-30, 30]; no volume.
[[nodiscard]] Case planeStack(int count, float opacity);

}  // namespace diaphane::test
