#include "SyntheticScenes.h"

#include <array>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>
#include <map>
#include <utility>

namespace diaphane::test {

Mesh quadMesh(const glm::dvec3& centre, const glm::dvec3& u, const glm::dvec3& v) {
  Mesh mesh;
  for (const glm::dvec3& corner :
       {centre - u - v, centre + u - v, centre + u + v, centre - u + v}) {
    mesh.positions.emplace_back(corner);
  }
  mesh.indices = {0, 1, 2, 0, 2, 3};
  mesh.computeNormals();
  return mesh;
}

Mesh sphereMesh(const glm::dvec3& centre, double radius, int subdivisions) {
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<glm::dvec3> points = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0},
                                    {0, -1, g}, {0, 1, g}, {0, -1, -g}, {0, 1, -g},
                                    {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  for (glm::dvec3& point : points) point = glm::normalize(point);
  std::vector<std::uint32_t> triangles = {0, 11, 5, 0, 5,  1,  0,  1,  7,  0,  7, 10, 0, 10, 11,
                                          1, 5,  9, 5, 11, 4,  11, 10, 2,  10, 7, 6,  7, 1,  8,
                                          3, 9,  4, 3, 4,  2,  3,  2,  6,  3,  6, 8,  3, 8,  9,
                                          4, 9,  5, 2, 4,  11, 6,  2,  10, 8,  6, 7,  9, 8,  1};
  for (int level = 0; level < subdivisions; ++level) {
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> midpoints;
    const auto midpoint = [&](std::uint32_t a, std::uint32_t b) {
      const auto key = std::minmax(a, b);
      const auto found = midpoints.find(key);
      if (found != midpoints.end()) return found->second;
      points.push_back(glm::normalize(points[a] + points[b]));
      const auto index = static_cast<std::uint32_t>(points.size() - 1);
      midpoints.emplace(key, index);
      return index;
    };
    std::vector<std::uint32_t> finer;
    for (std::size_t t = 0; t < triangles.size(); t += 3) {
      const std::uint32_t a = triangles[t], b = triangles[t + 1], c = triangles[t + 2];
      const std::uint32_t ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca});
    }
    triangles = std::move(finer);
  }
  Mesh mesh;
  for (const glm::dvec3& point : points) {
    mesh.positions.emplace_back(centre + point * radius);
    mesh.normals.emplace_back(point);  // the exact sphere normal
  }
  mesh.indices = std::move(triangles);
  return mesh;
}

Mesh boxMesh(const glm::dvec3& centre, const glm::dvec3& halfSize, double degreesAboutZ) {
  const glm::dmat4 rotation = glm::rotate(glm::dmat4(1.0), glm::radians(degreesAboutZ), {0, 0, 1});
  Mesh mesh;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 local((corner & 1) != 0 ? halfSize.x : -halfSize.x,
                           (corner & 2) != 0 ? halfSize.y : -halfSize.y,
                           (corner & 4) != 0 ? halfSize.z : -halfSize.z);
    mesh.positions.emplace_back(centre + glm::dvec3(rotation * glm::dvec4(local, 1.0)));
  }
  // Outward-facing, counter-clockwise seen from outside.
  mesh.indices = {0, 2, 3, 0, 3, 1, 4, 5, 7, 4, 7, 6, 0, 1, 5, 0, 5, 4,
                  2, 6, 7, 2, 7, 3, 0, 4, 6, 0, 6, 2, 1, 3, 7, 1, 7, 5};
  mesh.computeNormals();
  return mesh;
}

std::shared_ptr<Volume> centredVolume(glm::ivec3 dims, double spacing,
                                      const std::function<int(glm::ivec3)>& value) {
  std::vector<std::int16_t> voxels(static_cast<std::size_t>(dims.x) *
                                   static_cast<std::size_t>(dims.y) *
                                   static_cast<std::size_t>(dims.z));
  for (int k = 0; k < dims.z; ++k) {
    for (int j = 0; j < dims.y; ++j) {
      for (int i = 0; i < dims.x; ++i) {
        voxels[static_cast<std::size_t>(i + dims.x * (j + dims.y * k))] =
            static_cast<std::int16_t>(value({i, j, k}));
      }
    }
  }
  glm::dmat4 indexToPatient = glm::scale(glm::dmat4(1.0), glm::dvec3(spacing));
  // Voxel centres at (index - (n - 1) / 2) * spacing, so the box of whole voxels is centred.
  indexToPatient[3] = glm::dvec4(-0.5 * (glm::dvec3(dims) - 1.0) * spacing, 1.0);
  return std::make_shared<Volume>(dims, indexToPatient, std::move(voxels));
}

void addSegment(Case& scene, const std::string& name, Mesh mesh, const glm::vec3& color,
                float opacity) {
  Segment segment;
  segment.name = name;
  segment.defaultColor = color;
  segment.mesh = std::make_shared<Mesh>(std::move(mesh));
  scene.segments.push_back(std::move(segment));
  scene.syncAppearances();
  scene.visualState.segments.back().opacity = opacity;
}

void useConstantTransferFunction(VisualState& state, const glm::vec3& color, float alpha) {
  state.windowing = {0.0, 2000.0};
  state.transferFunction.enabled = true;
  state.transferFunction.points = {{-1000.0, glm::vec4(color, alpha)},
                                   {1000.0, glm::vec4(color, alpha)}};
}

VisualState stateWithTransferFunction(const Windowing& windowing,
                                      const std::vector<TransferFunctionPoint>& points) {
  VisualState state;
  state.windowing = windowing;
  state.transferFunction.enabled = true;
  state.transferFunction.points = points;
  return state;
}

Camera frontCamera(double distance) {
  Camera camera;
  camera.position = {0.0, -distance, 0.0};
  camera.focalPoint = {0.0, 0.0, 0.0};
  camera.viewUp = {0.0, 0.0, 1.0};
  camera.viewAngleDegrees = 30.0;
  return camera;
}

Case homogeneousSlab(float alpha) {
  Case scene;
  scene.name = "slab";
  scene.volume = centredVolume({30, 20, 30}, 2.0, [](glm::ivec3) { return 100; });
  useConstantTransferFunction(scene.visualState, {1.0F, 1.0F, 1.0F}, alpha);
  scene.visualState.renderMode = RenderMode::VolumeOnly;
  return scene;
}

Case linearRamp(float peakAlpha, double halfWidthHu) {
  Case scene;
  scene.name = "ramp";
  scene.volume =
      centredVolume({30, 20, 30}, 2.0, [](glm::ivec3 index) { return -200 + 20 * index.y; });
  scene.visualState.windowing = {0.0, 400.0};
  scene.visualState.transferFunction.enabled = true;
  scene.visualState.transferFunction.points = {{-halfWidthHu, {1.0F, 1.0F, 1.0F, 0.0F}},
                                               {0.0, {1.0F, 1.0F, 1.0F, peakAlpha}},
                                               {halfWidthHu, {1.0F, 1.0F, 1.0F, 0.0F}}};
  scene.visualState.background = {0.0F, 0.0F, 0.0F};
  scene.visualState.renderMode = RenderMode::VolumeOnly;
  return scene;
}

Case colouredPlanes(float opacity) {
  Case scene;
  scene.name = "planes";
  const std::array<glm::vec3, 3> colours{
      {{1.0F, 0.0F, 0.0F}, {0.0F, 1.0F, 0.0F}, {0.0F, 0.0F, 1.0F}}};
  for (int i = 0; i < 3; ++i) {
    addSegment(scene, "plane " + std::to_string(i),
               quadMesh({0.0, -10.0 + 10.0 * i, 0.0}, {30.0, 0.0, 0.0}, {0.0, 0.0, 30.0}),
               colours[static_cast<std::size_t>(i)], opacity);
  }
  scene.visualState.renderMode = RenderMode::MeshesOnly;
  return scene;
}

Case nestedSpheres() {
  Case scene;
  scene.name = "spheres";
  scene.volume = centredVolume({40, 40, 40}, 2.0, [](glm::ivec3 index) {
    const double r = glm::length(glm::dvec3(index) - 19.5) * 2.0;
    return static_cast<int>(std::lround(400.0 - 8.0 * r));
  });
  scene.visualState.windowing = {0.0, 800.0};
  scene.visualState.transferFunction.points = {{-400.0, {0.0F, 0.0F, 0.0F, 0.0F}},
                                               {0.0, {0.2F, 0.4F, 1.0F, 0.0F}},
                                               {200.0, {1.0F, 0.8F, 0.3F, 0.05F}},
                                               {400.0, {1.0F, 1.0F, 1.0F, 0.2F}}};
  addSegment(scene, "inner", sphereMesh({0, 0, 0}, 12.0, 3), {1.0F, 0.2F, 0.2F}, 0.6F);
  addSegment(scene, "middle", sphereMesh({0, 0, 0}, 24.0, 3), {0.2F, 1.0F, 0.2F}, 0.35F);
  addSegment(scene, "outer", sphereMesh({0, 0, 0}, 36.0, 3), {0.3F, 0.5F, 1.0F}, 0.25F);
  scene.visualState.renderMode = RenderMode::Hybrid;
  return scene;
}

Case crossingBars() {
  Case scene;
  scene.name = "crossing bars";
  scene.volume = centredVolume({30, 30, 30}, 2.0, [](glm::ivec3 index) { return index.z * 30; });
  scene.visualState.windowing = {400.0, 1000.0};
  scene.visualState.transferFunction.points = {{0.0, {0.9F, 0.9F, 0.9F, 0.0F}},
                                               {900.0, {0.9F, 0.9F, 0.9F, 0.03F}}};
  addSegment(scene, "bar A", boxMesh({0, 0, 0}, {25.0, 3.0, 20.0}, 30.0), {1.0F, 0.3F, 0.1F}, 0.5F);
  addSegment(scene, "bar B", boxMesh({0, 0, 0}, {25.0, 3.0, 20.0}, -30.0), {0.1F, 0.5F, 1.0F},
             0.5F);
  scene.visualState.renderMode = RenderMode::Hybrid;
  return scene;
}

Case meshThroughVolumeBoundary() {
  Case scene;
  scene.name = "boundary";
  scene.volume =
      centredVolume({30, 20, 30}, 2.0, [](glm::ivec3 index) { return 50 * (index.x % 7); });
  scene.visualState.windowing = {150.0, 400.0};
  scene.visualState.transferFunction.points = {{0.0, {0.2F, 0.9F, 0.4F, 0.0F}},
                                               {300.0, {1.0F, 1.0F, 0.6F, 0.08F}}};
  addSegment(scene, "sphere", sphereMesh({0.0, -20.0, 0.0}, 15.0, 3), {1.0F, 0.4F, 0.8F}, 0.5F);
  scene.visualState.renderMode = RenderMode::Hybrid;
  return scene;
}

Case planeStack(int count, float opacity) {
  Case scene;
  scene.name = "plane stack";
  for (int i = 0; i < count; ++i) {
    const double y = -30.0 + 60.0 * i / std::max(count - 1, 1);
    const float hue = static_cast<float>(i) / static_cast<float>(count);
    addSegment(scene, "plane " + std::to_string(i),
               quadMesh({0.0, y, 0.0}, {30.0, 0.0, 0.0}, {0.0, 0.0, 30.0}), {hue, 1.0F - hue, 0.5F},
               opacity);
  }
  scene.visualState.renderMode = RenderMode::MeshesOnly;
  return scene;
}

}  // namespace diaphane::test
