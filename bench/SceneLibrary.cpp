#include "SceneLibrary.h"

#include <cmath>
#include <filesystem>
#include <random>

#include "SyntheticScenes.h"
#include "io/CaseLoader.h"
#include "model/Diagnostics.h"

namespace diaphane::bench {
namespace {

// An icosphere of 20 * 4^5 = 20480 triangles.
constexpr int kSphereSubdivisions = 5;

Camera anterior(const Case& sceneCase) {
  return *Camera::named("anterior", sceneCase.sceneBounds(), 16.0 / 9.0);
}

BenchScene made(std::string name, std::string description, Case sceneCase) {
  sceneCase.syncAppearances();
  auto shared = std::make_shared<Case>(std::move(sceneCase));
  const Camera camera = anterior(*shared);
  return {std::move(name), std::move(description), std::move(shared), camera};
}

// Concentric translucent spheres around `centre`, radii spread up to `outer`: every ray through
// the middle crosses 2 * count surfaces.
void addNestedSpheres(Case& sceneCase, const glm::dvec3& centre, double outer, int count) {
  for (int i = 0; i < count; ++i) {
    const double radius = outer * (i + 1) / count;
    const float hue = static_cast<float>(i) / static_cast<float>(count);
    test::addSegment(sceneCase, "shell " + std::to_string(i + 1),
                     test::sphereMesh(centre, radius, kSphereSubdivisions),
                     {0.9F - 0.6F * hue, 0.3F + 0.5F * hue, 0.4F + 0.4F * hue}, 0.25F);
  }
}

// A body-like phantom: air, a soft-tissue cylinder with organs of different HU and a few bones,
// smooth enough to be a fair volume and cheap to make.
std::int16_t phantomValue(const glm::dvec3& p, const glm::dvec3& half) {
  const double body = (p.x * p.x) / (half.x * half.x * 0.8) + (p.y * p.y) / (half.y * half.y * 0.6);
  if (body > 1.0) return -1000;
  const double organ = std::sin(p.x * 0.05) * std::cos(p.y * 0.04) * std::sin(p.z * 0.03);
  const double bone = std::hypot(p.x, p.y + 0.5 * half.y) < 0.12 * half.x ? 700.0 : 0.0;
  return static_cast<std::int16_t>(std::lround(40.0 + 60.0 * organ + bone));
}

std::shared_ptr<Volume> phantomVolume(glm::ivec3 dims, glm::dvec3 spacing) {
  glm::dmat4 indexToPatient(1.0);
  for (int axis = 0; axis < 3; ++axis) {
    indexToPatient[axis][axis] = spacing[axis];
    indexToPatient[3][axis] = -0.5 * (dims[axis] - 1) * spacing[axis];
  }
  const glm::dvec3 half = 0.5 * glm::dvec3(dims) * spacing;
  std::vector<std::int16_t> voxels(static_cast<std::size_t>(dims.x) *
                                   static_cast<std::size_t>(dims.y) *
                                   static_cast<std::size_t>(dims.z));
  std::size_t i = 0;
  for (int k = 0; k < dims.z; ++k) {
    for (int j = 0; j < dims.y; ++j) {
      for (int x = 0; x < dims.x; ++x) {
        voxels[i++] = phantomValue(glm::dvec3(indexToPatient * glm::dvec4(x, j, k, 1.0)), half);
      }
    }
  }
  return std::make_shared<Volume>(dims, indexToPatient, std::move(voxels));
}

// `count` spheres of 20480 triangles at random places inside the volume box.
void addOrgans(Case& sceneCase, int count, const Bounds& box) {
  std::mt19937 random(20261213U);
  std::uniform_real_distribution<double> unit(0.2, 0.8);
  const glm::dvec3 size = box.max - box.min;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 centre = box.min + glm::dvec3(unit(random), unit(random), unit(random)) * size;
    const double radius = 0.08 * std::min({size.x, size.y, size.z}) * (0.5 + unit(random));
    test::addSegment(
        sceneCase, "organ " + std::to_string(i + 1),
        test::sphereMesh(centre, radius, kSphereSubdivisions),
        {static_cast<float>(unit(random)), 0.5F, static_cast<float>(1.0 - unit(random))},
        i % 3 == 0 ? 1.0F : 0.4F);
  }
}

}  // namespace

BenchScene SceneLibrary::demo(const std::string& casePath) {
  Diagnostics diagnostics;
  Case sceneCase = CaseLoader::open({casePath}, diagnostics);
  return made("demo", "demo case: real CT 122x101x30 at 3 mm, 40 real organ meshes",
              std::move(sceneCase));
}

std::optional<BenchScene> SceneLibrary::philipsNested(const std::string& sharedDataRoot) {
  const std::filesystem::path series =
      std::filesystem::path(sharedDataRoot) / "philips-head-phantom-ct" / "series";
  if (sharedDataRoot.empty() || !std::filesystem::exists(series)) return std::nullopt;
  Diagnostics diagnostics;
  Case sceneCase = CaseLoader::open({series.string()}, diagnostics);
  const Bounds box = sceneCase.sceneBounds();
  const glm::dvec3 size = box.max - box.min;
  addNestedSpheres(sceneCase, 0.5 * (box.min + box.max), 0.45 * std::min({size.x, size.y, size.z}),
                   8);
  sceneCase.visualState.windowing = {40.0, 400.0};
  return made("philips-nested",
              "Philips head phantom CT 512x512 (gantry tilt), 8 nested translucent spheres",
              std::move(sceneCase));
}

BenchScene SceneLibrary::paperCase(int number) {
  const bool first = number == 1;
  Case sceneCase;
  sceneCase.name = first ? "paper-case-1" : "paper-case-2";
  sceneCase.volume = phantomVolume({512, 512, first ? 661 : 178}, {0.7, 0.7, first ? 0.5 : 1.25});
  addOrgans(sceneCase, first ? 13 : 20, sceneCase.sceneBounds());
  const std::string size = first ? "512x512x661, 13 spheres (266 k triangles)"
                                 : "512x512x178, 20 spheres (410 k triangles)";
  std::string name = sceneCase.name;  // copied before the case is moved from
  return made(std::move(name),
              "generated at the paper's Case " + std::to_string(number) + " size: " + size,
              std::move(sceneCase));
}

std::vector<BenchScene> SceneLibrary::analytic() {
  std::vector<BenchScene> scenes;
  scenes.push_back(made("analytic-nested-spheres", "three translucent spheres in a graded volume",
                        test::nestedSpheres()));
  scenes.push_back(made("analytic-crossing-bars",
                        "two translucent bars crossing in depth, in a volume",
                        test::crossingBars()));
  scenes.push_back(
      made("analytic-slab", "a homogeneous slab, alpha 0.05 per mm", test::homogeneousSlab(0.05F)));
  for (BenchScene& scene : scenes) scene.camera = test::frontCamera();
  return scenes;
}

}  // namespace diaphane::bench
