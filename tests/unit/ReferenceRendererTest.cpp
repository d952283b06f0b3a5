// The CPU reference renderer against closed forms. Every expected value here is computed in the
// test from the scene's geometry (ray-box, ray-plane and ray-ellipsoid chords, brute-force
// triangle crossings, the Blinn-Phong headlight written out, an independent fine march), never
// by calling the reference's own clipper, BVH, shading or compositing; only `PixelRay::through`
// is shared, to get the very ray the renderer casts. Colours are compared in double
// (`ReferenceImage::color`), not in 8 bits, and each tolerance says where it comes from.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "BruteForceCrossings.h"
#include "Mismatches.h"
#include "SyntheticScenes.h"
#include "reference/HeatColorScale.h"
#include "reference/PixelRay.h"
#include "reference/ReferenceRenderer.h"
#include "reference/SurfaceShading.h"

using namespace diaphane;
using namespace diaphane::reference;

namespace {

constexpr glm::ivec2 kSize{64, 48};
// An odd size has a centre pixel: its ndc is exactly (0, 0), so its ray is the optical axis,
// the +y axis through the origin for `frontCamera`.
constexpr glm::ivec2 kOddSize{63, 47};
constexpr glm::ivec2 kCentre{31, 23};

// ---------------------------------------------------------------------------------------------
// Cameras and rays

struct View {
  glm::ivec2 size{0};
  glm::dmat4 view{1.0};
  glm::dmat4 projection{1.0};
  glm::dmat4 inverseViewProjection{1.0};

  [[nodiscard]] PixelRay ray(int x, int y) const {
    return PixelRay::through({x + 0.5, y + 0.5}, size, inverseViewProjection);
  }
  [[nodiscard]] std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(x + size.x * y);
  }
};

View viewOf(const Case& scene, const Camera& camera, glm::ivec2 size) {
  View v;
  v.size = size;
  v.view = camera.view();
  v.projection = camera.projection(static_cast<double>(size.x) / size.y, scene.sceneBounds());
  v.inverseViewProjection = glm::inverse(v.projection * v.view);
  return v;
}

ReferenceImage renderScene(const Case& scene, const VisualState& state, const View& v,
                           const ReferenceSettings& settings = {}) {
  const ReferenceRenderer renderer(scene);
  return renderer.render(state, v.view, v.projection, v.size, settings);
}

template <typename Function>
void forEachPixel(const View& v, Function function) {
  for (int y = 0; y < v.size.y; ++y) {
    for (int x = 0; x < v.size.x; ++x) function(x, y);
  }
}

double maxAbs(const glm::dvec3& a, const glm::dvec3& b) {
  const glm::dvec3 d = glm::abs(a - b);
  return std::max({d.x, d.y, d.z});
}

std::string describe(const char* what, int x, int y, const glm::dvec3& got,
                     const glm::dvec3& expected) {
  char text[320];
  std::snprintf(text, sizeof text,
                "%s at pixel (%d, %d): got (%.15g, %.15g, %.15g), expected (%.15g, %.15g, %.15g)",
                what, x, y, got.x, got.y, got.z, expected.x, expected.y, expected.z);
  return text;
}

std::string describeCount(const char* what, int x, int y, std::uint32_t got,
                          std::uint32_t expected) {
  return std::string(what) + " at pixel (" + std::to_string(x) + ", " + std::to_string(y) +
         "): " + std::to_string(got) + " fragments, expected " + std::to_string(expected);
}

using test::Mismatches;

// ---------------------------------------------------------------------------------------------
// Independent geometry

struct Chord {
  double enter = 0.0;
  double exit = -1.0;
  [[nodiscard]] double length() const { return std::max(0.0, exit - enter); }
};

Chord intersect(Chord a, Chord b) { return {std::max(a.enter, b.enter), std::min(a.exit, b.exit)}; }

// The part of the ray segment [0, farT] inside an axis-aligned box: Liang-Barsky, the segment
// clipped against the six half-spaces in turn.
Chord boxChord(const PixelRay& ray, const glm::dvec3& low, const glm::dvec3& high) {
  Chord chord{0.0, ray.farT};
  for (int axis = 0; axis < 3; ++axis) {
    const double o = ray.origin[axis];
    const double d = ray.direction[axis];
    for (const auto& [bound, sign] : {std::pair{low[axis], -1.0}, std::pair{high[axis], 1.0}}) {
      // inside: sign * (o + t d - bound) <= 0
      const double p = sign * d;
      const double q = sign * (bound - o);
      if (p == 0.0) {
        if (q < 0.0) return {};
        continue;
      }
      const double t = q / p;
      if (p < 0.0)
        chord.enter = std::max(chord.enter, t);
      else
        chord.exit = std::min(chord.exit, t);
    }
  }
  return chord;
}

// The chord of an axis-aligned ellipsoid (centre, semi-axes), clipped to [0, farT].
Chord ellipsoidChord(const PixelRay& ray, const glm::dvec3& centre, const glm::dvec3& semiAxes) {
  const glm::dvec3 o = (ray.origin - centre) / semiAxes;
  const glm::dvec3 d = ray.direction / semiAxes;
  const double a = glm::dot(d, d);
  const double halfB = glm::dot(o, d);
  const double c = glm::dot(o, o) - 1.0;
  const double discriminant = halfB * halfB - a * c;
  if (discriminant <= 0.0) return {};
  const double root = std::sqrt(discriminant);
  return intersect({(-halfB - root) / a, (-halfB + root) / a}, {0.0, ray.farT});
}

// The whole-voxel box of an axis-aligned volume, in patient millimetres.
std::pair<glm::dvec3, glm::dvec3> volumeBox(const Volume& volume) {
  const glm::dvec3 a = volume.toPatient(glm::dvec3(-0.5));
  const glm::dvec3 b = volume.toPatient(glm::dvec3(volume.dimensions()) - 0.5);
  return {glm::min(a, b), glm::max(a, b)};
}

// ---------------------------------------------------------------------------------------------
// Independent shading and compositing

// The two-sided Blinn-Phong headlight of docs/rendering.md, written out: for |n.v| = c the
// straight colour is colour (ambient + diffuse c) + specular c^shininess (white), at most 1,
// premultiplied by the opacity.
glm::dvec4 headlit(const glm::vec3& colour, float opacity, double c) {
  const glm::dvec3 straight =
      glm::dvec3(colour) * (SurfaceShading::kAmbient + SurfaceShading::kDiffuse * c) +
      SurfaceShading::kSpecular * std::pow(c, SurfaceShading::kShininess);
  const double a = static_cast<double>(opacity);
  return {glm::clamp(straight, 0.0, 1.0) * a, a};
}

void over(glm::dvec4& accumulated, const glm::dvec4& premultiplied) {
  accumulated += (1.0 - accumulated.a) * premultiplied;
}

glm::dvec3 onBackground(const glm::dvec4& accumulated, const glm::vec3& background) {
  return glm::dvec3(accumulated) + (1.0 - accumulated.a) * glm::dvec3(background);
}

// a slab of length l: alpha 1 - (1 - a)^(l / unit), colour scaled alike.
glm::dvec4 slab(const glm::dvec4& premultiplied, double length, double unit) {
  if (premultiplied.a <= 0.0) return glm::dvec4(0.0);
  const double corrected = 1.0 - std::pow(1.0 - premultiplied.a, length / unit);
  return premultiplied * (corrected / premultiplied.a);
}

// ---------------------------------------------------------------------------------------------
// Brute-force mesh crossings of the segments the state draws (tests/support/BruteForceCrossings).
using test::Crossing;

std::vector<Crossing> bruteForceCrossings(const Case& scene, const VisualState& state,
                                          const PixelRay& ray, bool& ambiguous) {
  std::vector<const Mesh*> meshes;
  std::vector<bool> drawn;
  for (std::size_t s = 0; s < scene.segments.size(); ++s) {
    meshes.push_back(scene.segments[s].mesh.get());
    drawn.push_back(state.segments[s].visible && state.segments[s].opacity > 0.0F);
  }
  return test::bruteForceCrossings(meshes, drawn, ray, 0.0, ray.farT, ambiguous);
}

struct TestFragment {
  double t = 0.0;
  glm::dvec4 premultiplied{0.0};
  std::uint32_t segment = 0;
  glm::dvec3 point{0.0};
};

std::vector<TestFragment> shadeCrossings(const VisualState& state, const PixelRay& ray,
                                         const std::vector<Crossing>& crossings) {
  std::vector<TestFragment> fragments;
  for (const Crossing& crossing : crossings) {
    const SegmentAppearance& look = state.segments[crossing.segment];
    const double c = std::abs(glm::dot(glm::normalize(crossing.normal), ray.direction));
    fragments.push_back(
        {crossing.t, headlit(look.color, look.opacity, c), crossing.segment, crossing.point});
  }
  return fragments;
}

// ---------------------------------------------------------------------------------------------
// Independent volume sampling and march

// Trilinear HU with clamp to edge, from the voxels.
double trilinear(const Volume& volume, const glm::dvec3& index) {
  const glm::ivec3 n = volume.dimensions();
  const glm::dvec3 p = glm::clamp(index, glm::dvec3(0.0), glm::dvec3(n - 1));
  const glm::ivec3 i0(glm::floor(p));
  const glm::dvec3 f = p - glm::dvec3(i0);
  double sum = 0.0;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::ivec3 o((corner & 1) != 0, (corner & 2) != 0, (corner & 4) != 0);
    const glm::ivec3 i = glm::min(i0 + o, n - 1);
    const double w =
        (o.x != 0 ? f.x : 1.0 - f.x) * (o.y != 0 ? f.y : 1.0 - f.y) * (o.z != 0 ? f.z : 1.0 - f.z);
    sum += w * volume.at(i.x, i.y, i.z);
  }
  return sum;
}

// Windowing, then the transfer function (piecewise linear, constant beyond the ends),
// premultiplied. Only for states without colour adjustment.
glm::dvec4 classify(const VisualState& state, double hu) {
  const double low = state.windowing.level - 0.5 * state.windowing.width;
  if (hu < low || hu > low + state.windowing.width) return glm::dvec4(0.0);
  const auto& points = state.transferFunction.points;
  glm::dvec4 straight = glm::dvec4(points.front().rgba);
  if (hu >= points.back().hu) straight = glm::dvec4(points.back().rgba);
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    if (hu >= points[i].hu && hu < points[i + 1].hu) {
      const double f = (hu - points[i].hu) / (points[i + 1].hu - points[i].hu);
      straight = glm::dvec4(points[i].rgba) * (1.0 - f) + glm::dvec4(points[i + 1].rgba) * f;
    }
  }
  const double alpha = std::clamp(straight.a, 0.0, 1.0);
  return {glm::dvec3(straight) * alpha, alpha};
}

// The pixel by a midpoint rule on pieces of at most `step` mm, cut also at every fragment, with
// the fragments composited at their depths.
glm::dvec4 marchIndependently(const Case& scene, const VisualState& state, const PixelRay& ray,
                              const std::vector<TestFragment>& fragments, double step) {
  const Volume& volume = *scene.volume;
  const glm::dmat4 toIndex = volume.patientToIndex();
  const auto [low, high] = volumeBox(volume);
  const Chord chord = boxChord(ray, low, high);
  const double unit = state.transferFunction.unitDistanceMm;
  glm::dvec4 accumulated(0.0);
  std::size_t next = 0;
  if (chord.length() > 0.0) {
    while (next < fragments.size() && fragments[next].t < chord.enter)
      over(accumulated, fragments[next++].premultiplied);
    const auto pieces = static_cast<long>(std::ceil((chord.exit - chord.enter) / step));
    for (long k = 0; k < pieces; ++k) {
      const double end = std::min(chord.enter + static_cast<double>(k + 1) * step, chord.exit);
      double from = chord.enter + static_cast<double>(k) * step;
      while (true) {
        const bool split = next < fragments.size() && fragments[next].t < end;
        const double to = split ? fragments[next].t : end;
        if (to > from) {
          const glm::dvec3 index(toIndex * glm::dvec4(ray.at(0.5 * (from + to)), 1.0));
          over(accumulated, slab(classify(state, trilinear(volume, index)), to - from, unit));
        }
        if (!split) break;
        over(accumulated, fragments[next++].premultiplied);
        from = to;
      }
    }
  }
  while (next < fragments.size()) over(accumulated, fragments[next++].premultiplied);
  return accumulated;
}

}  // namespace

class ReferenceRendererTest : public QObject {
  Q_OBJECT
 private slots:
  // A homogeneous slab: each pixel is 1 - (1 - a0)^(L / unit) (over the background) with L the
  // exact length of its ray inside the box, whatever the step and the jitter. With a constant
  // sample the opacity correction makes the pieces multiply to exactly one slab of the whole
  // length, so the only error is rounding: ~1e-16 per piece in pow and over, < 2000 pieces,
  // hence 1e-9 (with room to spare). A piece lost or counted twice, even 0.001 mm of it, would
  // move a pixel by > 1e-6 (the derivative -(1 - a0)^L ln(1 - a0) is > 2e-3 per mm for L <= 60).
  void homogeneousSlabIsExactForEveryStep() {
    const float alpha = 0.05F;
    const Case scene = test::homogeneousSlab(alpha);
    VisualState state = scene.visualState;
    state.background = {0.25F, 0.5F, 0.125F};
    const View v = viewOf(scene, test::frontCamera(150.0), kSize);
    // The slab's float alpha is exact in the float table, so a0 is exactly that float.
    const double a0 = static_cast<double>(alpha);
    struct Config {
      double step;
      bool jitter;
      double unit;
    };
    const Config configs[] = {{0.0, false, 1.0}, {1.0, false, 1.0}, {3.7, false, 1.0},
                              {0.0, true, 1.0},  {1.0, true, 1.0},  {3.7, true, 1.0},
                              {3.7, true, 2.5}};
    for (const Config& config : configs) {
      state.transferFunction.unitDistanceMm = config.unit;
      ReferenceSettings settings;
      settings.stepMm = config.step;
      settings.jitter = config.jitter;
      settings.jitterSeed = 12345;
      const ReferenceImage image = renderScene(scene, state, v, settings);
      double worst = 0.0;
      std::string where;
      int oblique = 0;  // rays leaving through a side face: L not the 40 mm depth
      int inside = 0;
      forEachPixel(v, [&](int x, int y) {
        const double length =
            boxChord(v.ray(x, y), {-30.0, -20.0, -30.0}, {30.0, 20.0, 30.0}).length();
        if (length > 0.0) ++inside;
        if (length > 0.0 && std::abs(length - 40.0) > 0.5) ++oblique;
        const double a = 1.0 - std::pow(1.0 - a0, length / config.unit);
        const glm::dvec3 expected = onBackground({a, a, a, a}, state.background);
        const glm::dvec3& got = image.color[v.index(x, y)];
        if (maxAbs(got, expected) > worst) {
          worst = maxAbs(got, expected);
          where = describe("slab", x, y, got, expected);
        }
      });
      QVERIFY2(worst <= 1e-9,
               (where + " step " + std::to_string(config.step) + (config.jitter ? " jittered" : ""))
                   .c_str());
      QVERIFY(inside > 1000);
      QVERIFY(oblique > 100);
    }
  }

  // Three planes in front of each other: inside all quads the pixel is
  // s1 + (1 - a1) s2 + (1 - a1)(1 - a2) s3 (+ the rest of the background), outside it is the
  // background, and near the silhouettes, where the perspective shows only the front one or two,
  // it is the composite of those. The normal is (0, -1, 0) exactly (float corners, axis-aligned
  // quads), so |n.v| = |dir.y| and the closed form holds to rounding: 1e-12.
  // The quads' diagonals lie on the pixel rays x = y + 8 here (to 1e-9 mm), so this also checks
  // that a ray through the shared edge gives one fragment, not two or none.
  void colouredPlanesCompositeInDepthOrder() {
    const Case scene = test::colouredPlanes(0.4F);
    VisualState state = scene.visualState;
    state.background = {0.1F, 0.2F, 0.3F};
    const View v = viewOf(scene, test::frontCamera(150.0), kSize);
    const ReferenceImage image = renderScene(scene, state, v);
    Mismatches mismatches;
    int threes = 0, zeros = 0, partial = 0, onDiagonal = 0;
    forEachPixel(v, [&](int x, int y) {
      const PixelRay ray = v.ray(x, y);
      glm::dvec4 accumulated(0.0);
      std::uint32_t count = 0;
      for (std::size_t i = 0; i < 3; ++i) {
        const double planeY = -10.0 + 10.0 * static_cast<double>(i);
        const glm::dvec3 p = ray.at((planeY - ray.origin.y) / ray.direction.y);
        const double margin = 30.0 - std::max(std::abs(p.x), std::abs(p.z));
        if (std::abs(margin) < 1e-6) return;  // on a quad's outer edge: either answer is right
        if (i == 0 && x == y + 8 && std::abs(p.x - p.z) < 1e-9) ++onDiagonal;
        if (margin < 0.0) continue;
        ++count;
        over(accumulated, headlit(state.segments[i].color, state.segments[i].opacity,
                                  std::abs(ray.direction.y)));
      }
      const std::size_t i = v.index(x, y);
      mismatches.require(image.fragmentCounts[i] == count, [&] {
        return describeCount("planes", x, y, image.fragmentCounts[i], count);
      });
      const glm::dvec3 expected = onBackground(accumulated, state.background);
      mismatches.require(maxAbs(image.color[i], expected) <= 1e-12,
                         [&] { return describe("planes", x, y, image.color[i], expected); });
      if (count == 3)
        ++threes;
      else if (count == 0)
        ++zeros;
      else
        ++partial;
    });
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(threes > 200);
    QVERIFY(zeros > 200);
    QVERIFY(partial > 20);
    QVERIFY(onDiagonal > 20);  // rays through the quads' shared diagonal, each counted once
  }

  // Nested spheres, meshes only. The centre ray is the +y axis, and the icosphere has a vertex
  // there (the midpoint of the icosahedron's edges (+-1, g, 0) and (+-1, -g, 0)), at exactly
  // (0, +-r, 0) with normal exactly (0, +-1, 0), shared by six triangles. So the ray crosses each
  // sphere twice with n.v = 1 up to rounding, and no tessellation error enters: 1e-9 (the ray's
  // own direction deviates from +y by ~1e-16). The six triangles at each vertex must give one
  // fragment per crossing: 6 in all. Elsewhere, the fragment count is checked against the
  // tessellation: a ray closer to the centre than a sphere's inradius (the smallest distance to
  // a facet plane, computed from the mesh) crosses it twice, one farther than its radius never.
  void nestedSpheresCentreRay() {
    const Case scene = test::nestedSpheres();
    VisualState state = scene.visualState;
    state.renderMode = RenderMode::MeshesOnly;
    const View v = viewOf(scene, test::frontCamera(), kOddSize);
    const ReferenceImage image = renderScene(scene, state, v);
    const std::size_t centre = v.index(kCentre.x, kCentre.y);
    QCOMPARE(image.fragmentCounts[centre], 6U);
    glm::dvec4 accumulated(0.0);
    for (const std::size_t s : {2U, 1U, 0U, 0U, 1U, 2U}) {  // outer, middle, inner, and back out
      over(accumulated, headlit(state.segments[s].color, state.segments[s].opacity, 1.0));
    }
    const glm::dvec3 expected = onBackground(accumulated, state.background);
    QVERIFY2(maxAbs(image.color[centre], expected) <= 1e-9,
             describe("centre", kCentre.x, kCentre.y, image.color[centre], expected).c_str());

    const double radii[] = {12.0, 24.0, 36.0};
    double inradius[3];
    for (std::size_t s = 0; s < 3; ++s) {
      const Mesh& mesh = *scene.segments[s].mesh;
      inradius[s] = radii[s];
      for (std::size_t i = 0; i + 2 < mesh.indices.size(); i += 3) {
        const glm::dvec3 a(mesh.positions[mesh.indices[i]]);
        const glm::dvec3 n =
            glm::normalize(glm::cross(glm::dvec3(mesh.positions[mesh.indices[i + 1]]) - a,
                                      glm::dvec3(mesh.positions[mesh.indices[i + 2]]) - a));
        inradius[s] = std::min(inradius[s], std::abs(glm::dot(n, a)));
      }
      QVERIFY(inradius[s] > 0.99 * radii[s]);  // a fine tessellation: sagitta < 1 %
    }
    Mismatches mismatches;
    int checked = 0;
    forEachPixel(v, [&](int x, int y) {
      const PixelRay ray = v.ray(x, y);
      const double distance = glm::length(glm::cross(-ray.origin, ray.direction));
      std::uint32_t count = 0;
      for (std::size_t s = 0; s < 3; ++s) {
        if (distance >= inradius[s] - 1e-6 && distance <= radii[s] + 1e-6)
          return;  // in the facets' band
        if (distance < inradius[s]) count += 2;
      }
      mismatches.require(image.fragmentCounts[v.index(x, y)] == count, [&] {
        return describeCount("spheres", x, y, image.fragmentCounts[v.index(x, y)], count);
      });
      ++checked;
    });
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(checked > kOddSize.x * kOddSize.y / 2);
  }

  // Fig. 1 of the paper: bar A is rotated +30 degrees about z, so its long axis is
  // (cos 30, sin 30, 0): at x < 0 (the left of the image, whose right is +x for this camera) it
  // is nearer the camera than bar B (rotated -30 degrees), at x > 0 farther. So the front surface
  // changes from A to B across the image, which no per-object sort can produce. Every pixel must
  // equal the composite of its own crossings, found by brute force and sorted by depth; the
  // normals are interpolated vertex normals in both, so they agree to rounding: 1e-10.
  void crossingBarsChangeOrderAcrossTheImage() {
    const Case scene = test::crossingBars();
    for (const RenderMode mode : {RenderMode::MeshesOnly, RenderMode::Hybrid}) {
      VisualState state = scene.visualState;
      state.renderMode = mode;
      const View v = viewOf(scene, test::frontCamera(150.0), kSize);
      const ReferenceImage image = renderScene(scene, state, v);
      Mismatches mismatches;
      int leftA = 0, rightB = 0, compared = 0, skipped = 0;
      forEachPixel(v, [&](int x, int y) {
        const PixelRay ray = v.ray(x, y);
        bool ambiguous = false;
        const std::vector<Crossing> crossings = bruteForceCrossings(scene, state, ray, ambiguous);
        if (ambiguous) {
          ++skipped;
          return;
        }
        const std::size_t i = v.index(x, y);
        const auto count = static_cast<std::uint32_t>(crossings.size());
        mismatches.require(image.fragmentCounts[i] == count, [&] {
          return describeCount("bars", x, y, image.fragmentCounts[i], count);
        });
        if (crossings.empty()) return;
        const std::vector<TestFragment> fragments = shadeCrossings(state, ray, crossings);
        const glm::dvec3& got = image.color[i];
        if (mode == RenderMode::MeshesOnly) {
          glm::dvec4 accumulated(0.0);
          for (const TestFragment& fragment : fragments) over(accumulated, fragment.premultiplied);
          const glm::dvec3 expected = onBackground(accumulated, state.background);
          mismatches.require(maxAbs(got, expected) <= 1e-10,
                             [&] { return describe("bars", x, y, got, expected); });
          ++compared;
        }
        // Where the bars are apart in depth (|x| > 6 mm) all of the front one comes first, and
        // its colour (A reddish, B bluish) dominates, with or without the volume.
        const double frontX = crossings.front().point.x;
        if (crossings.size() == 4 && frontX < -8.0) {
          mismatches.require(crossings.front().segment == 0 && got.r > got.b, [&] {
            return describe("left, A in front and redder", x, y, got, got);
          });
          ++leftA;
        } else if (crossings.size() == 4 && frontX > 8.0) {
          mismatches.require(crossings.front().segment == 1 && got.b > got.r, [&] {
            return describe("right, B in front and bluer", x, y, got, got);
          });
          ++rightB;
        }
      });
      QVERIFY2(mismatches.none(), mismatches.summary().c_str());
      QVERIFY(leftA > 100);
      QVERIFY(rightB > 100);
      QVERIFY(skipped < kSize.x * kSize.y / 50);
      if (mode == RenderMode::MeshesOnly) QVERIFY(compared > 500);
    }
  }

  // A sphere centred on the volume's front face. (1) The centre ray is the +y axis: it meets the
  // sphere at mesh vertices (0, -35, 0), outside the volume box, and (0, -5, 0), inside it, and
  // the volume along it is 25 HU everywhere (x = 0 is half-way between voxel columns of 0 and
  // 50 HU; HU varies with x only). So the pixel is, exactly: front fragment, 15 mm of volume,
  // back fragment, 25 mm of volume. Tolerance 1e-6: the table is float (relative 6e-8 on an
  // alpha of 0.0067) and nothing else is approximate. The same terms in another order (volume
  // first) must be far off, or the check would prove nothing.
  // (2) A few oblique rays against an independent midpoint march with a 0.002 mm step.
  // (3) Hybrid and meshes-only images are identical wherever the ray misses the volume box and
  // differ wherever it crosses more than 1 mm of it.
  void meshCrossingTheVolumeBoundary() {
    const Case scene = test::meshThroughVolumeBoundary();
    const VisualState& state = scene.visualState;
    QVERIFY(state.colorAdjustment.isIdentity());
    const View v = viewOf(scene, test::frontCamera(), kOddSize);
    const ReferenceImage hybrid = renderScene(scene, state, v);

    // (1)
    const auto& look = state.segments[0];
    const glm::dvec4 surface = headlit(look.color, look.opacity, 1.0);
    const glm::dvec4 sample = classify(state, 25.0);
    QVERIFY(sample.a > 0.006);
    glm::dvec4 accumulated(0.0);
    over(accumulated, surface);
    over(accumulated, slab(sample, 15.0, 1.0));
    over(accumulated, surface);
    over(accumulated, slab(sample, 25.0, 1.0));
    const glm::dvec3 expected = onBackground(accumulated, state.background);
    const glm::dvec3& centre = hybrid.color[v.index(kCentre.x, kCentre.y)];
    QCOMPARE(hybrid.fragmentCounts[v.index(kCentre.x, kCentre.y)], 2U);
    QVERIFY2(maxAbs(centre, expected) <= 1e-6,
             describe("centre", kCentre.x, kCentre.y, centre, expected).c_str());
    glm::dvec4 volumeFirst(0.0);
    over(volumeFirst, slab(sample, 15.0, 1.0));
    over(volumeFirst, surface);
    over(volumeFirst, surface);
    over(volumeFirst, slab(sample, 25.0, 1.0));
    QVERIFY(maxAbs(onBackground(volumeFirst, state.background), expected) > 1e-3);

    // (2) HU varies along these rays (x drifts by < 1 mm over the box, across voxel columns), so
    // the renderer's midpoint rule at its fine step (0.25 mm) has a discretisation error: at most
    // about (depth) * step^2 / 24 * |second derivative of the emission-absorption integrand|,
    // and with alpha <= 0.08 per mm, HU linear in x within a voxel and kinks only where the ray
    // crosses a voxel column, that is well under 1e-5 (measured: ~1e-7). Tolerance 1e-5; an
    // order or split error moves these pixels by > 1e-3, as (1) shows.
    int marched = 0;
    for (const glm::ivec2 offset :
         {glm::ivec2{2, 1}, glm::ivec2{-3, 2}, glm::ivec2{1, -3}, glm::ivec2{-2, -2}}) {
      const int x = kCentre.x + offset.x;
      const int y = kCentre.y + offset.y;
      const PixelRay ray = v.ray(x, y);
      bool ambiguous = false;
      const std::vector<Crossing> crossings = bruteForceCrossings(scene, state, ray, ambiguous);
      if (ambiguous) continue;
      QCOMPARE(crossings.size(), std::size_t{2});
      const std::vector<TestFragment> fragments = shadeCrossings(state, ray, crossings);
      const auto [low, high] = volumeBox(*scene.volume);
      const Chord chord = boxChord(ray, low, high);
      QVERIFY(fragments[0].t < chord.enter);  // the front crossing is in front of the volume
      QVERIFY(fragments[1].t > chord.enter && fragments[1].t < chord.exit);
      const glm::dvec3 independent =
          onBackground(marchIndependently(scene, state, ray, fragments, 0.002), state.background);
      const glm::dvec3& got = hybrid.color[v.index(x, y)];
      QVERIFY2(maxAbs(got, independent) <= 2e-6,
               describe("oblique", x, y, got, independent).c_str());
      ++marched;
    }
    QVERIFY(marched >= 3);

    // (3)
    VisualState meshesOnly = state;
    meshesOnly.renderMode = RenderMode::MeshesOnly;
    const ReferenceImage meshes = renderScene(scene, meshesOnly, v);
    Mismatches mismatches;
    int outside = 0, through = 0;
    forEachPixel(v, [&](int x, int y) {
      const auto [low, high] = volumeBox(*scene.volume);
      const double length = boxChord(v.ray(x, y), low, high).length();
      const std::size_t i = v.index(x, y);
      if (length == 0.0) {
        mismatches.require(hybrid.color[i] == meshes.color[i], [&] {
          return describe("off the volume", x, y, hybrid.color[i], meshes.color[i]);
        });
        ++outside;
      } else if (length > 1.0) {
        mismatches.require(maxAbs(hybrid.color[i], meshes.color[i]) > 1e-4, [&] {
          return describe("through the volume", x, y, hybrid.color[i], meshes.color[i]);
        });
        ++through;
      }
    });
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(outside > 100);
    QVERIFY(through > 100);
  }

  // A smooth HU field (a Gaussian blob) rendered without jitter at steps 1.7, 0.85, 0.425 and
  // 0.2125 mm, against 1/32 mm. The opacity correction makes every step approximate the same
  // image, and the discretisation error falls as the step shrinks: second order for the midpoint
  // rule, so by about 4 per halving (measured: 4.2, 4.4, 3.2; the kinks of trilinear
  // interpolation at voxel centres make the factor vary, more so for steps that divide the voxel
  // spacing, hence the steps chosen off that grid). Required: by more than 2 at each halving.
  // The 1/32 mm image is itself off by ~4e-8 (measured against 1/128 mm), under 2 % of the
  // smallest error compared. The coarsest error must be visible (> 1e-5) or this proves nothing.
  void opacityCorrectionConverges() {
    Case scene;
    scene.name = "smooth";
    scene.volume = test::centredVolume({32, 32, 32}, 2.0, [](glm::ivec3 index) {
      const double r = glm::length(glm::dvec3(index) - 15.5) * 2.0;
      return static_cast<int>(std::lround(300.0 * std::exp(-r * r / (2.0 * 14.0 * 14.0))));
    });
    VisualState& state = scene.visualState;
    state.renderMode = RenderMode::VolumeOnly;
    state.windowing = {150.0, 500.0};
    state.transferFunction.points = {{0.0, {0.9F, 0.5F, 0.3F, 0.0F}},
                                     {300.0, {1.0F, 0.9F, 0.6F, 0.15F}}};
    const View v = viewOf(scene, test::frontCamera(250.0), {48, 36});
    ReferenceSettings settings;
    settings.stepMm = 1.0 / 32.0;
    const ReferenceImage fine = renderScene(scene, state, v, settings);
    std::vector<double> errors;
    std::string text = "largest errors at 1.7, 0.85, 0.425, 0.2125 mm:";
    for (const double step : {1.7, 0.85, 0.425, 0.2125}) {
      settings.stepMm = step;
      const ReferenceImage image = renderScene(scene, state, v, settings);
      double worst = 0.0;
      for (std::size_t i = 0; i < image.pixelCount(); ++i)
        worst = std::max(worst, maxAbs(image.color[i], fine.color[i]));
      errors.push_back(worst);
      text += " " + std::to_string(worst);
    }
    QVERIFY2(errors[0] > 1e-5, text.c_str());
    for (std::size_t i = 1; i < errors.size(); ++i)
      QVERIFY2(errors[i] < 0.5 * errors[i - 1], text.c_str());
  }

  // MIP of nestedSpheres: voxel (i, j, k) holds round(400 - 8 r), r = 2 |(i, j, k) - 19.5| mm.
  // Along the centre ray (x = z = 0, index 19.5 in i and k) the four voxels around the ray are
  // equal, and the largest are at j = 19, 20: r = 2 sqrt(0.75) = 1.73 mm, so 386 HU, flat over
  // the 2 mm between them, where midpoints fall at the fine and at the 1 mm step. The maximum is
  // therefore exactly 386 HU: grey (386 + 400) / 800 in the scene's window [-400, 400], and white
  // in a window whose top is 386 HU. Tolerance 1e-6 for the float table.
  void maximumIntensityOfTheCentreRay() {
    const Case scene = test::nestedSpheres();
    VisualState state = scene.visualState;
    state.renderMode = RenderMode::MaximumIntensity;
    state.background = {0.2F, 0.3F, 0.4F};
    const View v = viewOf(scene, test::frontCamera(), kOddSize);
    const std::size_t centre = v.index(kCentre.x, kCentre.y);
    for (const double step : {0.0, 1.0}) {
      ReferenceSettings settings;
      settings.stepMm = step;
      state.windowing = {0.0, 800.0};
      const ReferenceImage scenesWindow = renderScene(scene, state, v, settings);
      const double grey = (386.0 + 400.0) / 800.0;
      QVERIFY2(maxAbs(scenesWindow.color[centre], glm::dvec3(grey)) <= 1e-6,
               describe("MIP", kCentre.x, kCentre.y, scenesWindow.color[centre], glm::dvec3(grey))
                   .c_str());
      // The corner ray misses the volume box: background.
      QVERIFY(maxAbs(scenesWindow.color[0], glm::dvec3(state.background)) == 0.0);
      state.windowing = {386.0 - 150.0, 300.0};
      const ReferenceImage topWindow = renderScene(scene, state, v, settings);
      QVERIFY2(
          maxAbs(topWindow.color[centre], glm::dvec3(1.0)) <= 1e-6,
          describe("MIP, top 386", kCentre.x, kCentre.y, topWindow.color[centre], glm::dvec3(1.0))
              .c_str());
      state.windowing = {387.0 - 150.0, 300.0};  // one HU higher: no longer white
      const ReferenceImage higherWindow = renderScene(scene, state, v, settings);
      QVERIFY2(maxAbs(higherWindow.color[centre], glm::dvec3(299.0 / 300.0)) <= 1e-6,
               describe("MIP, top 387", kCentre.x, kCentre.y, higherWindow.color[centre],
                        glm::dvec3(299.0 / 300.0))
                   .c_str());
    }
  }

  // Depth-complexity mode on the planes: each pixel's count is the number of quads its ray
  // crosses (3 in the middle), its colour HeatColorScale::color(count, frame maximum = 3) (the
  // maximum, red, in the middle), the background where there is none.
  void depthComplexityCountsCrossings() {
    const Case scene = test::colouredPlanes(0.4F);
    VisualState state = scene.visualState;
    state.renderMode = RenderMode::DepthComplexity;
    state.background = {0.1F, 0.2F, 0.3F};
    const View v = viewOf(scene, test::frontCamera(150.0), kSize);
    const ReferenceImage image = renderScene(scene, state, v);
    QCOMPARE(image.maxFragmentCount, 3U);
    Mismatches mismatches;
    int counted[4] = {0, 0, 0, 0};
    forEachPixel(v, [&](int x, int y) {
      const PixelRay ray = v.ray(x, y);
      std::uint32_t count = 0;
      for (const double planeY : {-10.0, 0.0, 10.0}) {
        const glm::dvec3 p = ray.at((planeY - ray.origin.y) / ray.direction.y);
        const double margin = 30.0 - std::max(std::abs(p.x), std::abs(p.z));
        if (std::abs(margin) < 1e-6) return;
        if (margin > 0.0) ++count;
      }
      const std::size_t i = v.index(x, y);
      mismatches.require(image.fragmentCounts[i] == count, [&] {
        return describeCount("heat", x, y, image.fragmentCounts[i], count);
      });
      const glm::dvec3 expected =
          count == 0 ? glm::dvec3(state.background) : HeatColorScale::color(count, 3);
      mismatches.require(image.color[i] == expected,
                         [&] { return describe("heat", x, y, image.color[i], expected); });
      ++counted[count];
    });
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(counted[0] > 100 && counted[3] > 100 && counted[1] + counted[2] > 20);
    // The top of the scale is the last stop, red.
    QVERIFY(maxAbs(HeatColorScale::color(3, 3), {0.9, 0.1, 0.05}) < 1e-15);
  }

  // The ROI clips the volume: in the slab, a pixel is 1 - (1 - a0)^L with L the length of the
  // ray inside box and ROI together (exact, 1e-9 as for the slab), so a ray missing the ROI
  // shows the background. Box, sphere, and an ellipsoid reaching out of the volume.
  void roiClipsTheVolume() {
    const float alpha = 0.05F;
    const Case scene = test::homogeneousSlab(alpha);
    const View v = viewOf(scene, test::frontCamera(150.0), kSize);
    struct Region {
      RoiShape shape;
      glm::dvec3 centre;
      glm::dvec3 halfSize;
    };
    const Region regions[] = {{RoiShape::Box, {5.0, 0.0, -3.0}, {12.0, 50.0, 8.0}},
                              {RoiShape::Box, {-10.0, 12.0, 4.0}, {15.0, 5.0, 20.0}},
                              {RoiShape::Sphere, {0.0, 0.0, 0.0}, {15.0, 15.0, 15.0}},
                              {RoiShape::Sphere, {3.0, -5.0, 2.0}, {20.0, 30.0, 10.0}}};
    for (const Region& region : regions) {
      VisualState state = scene.visualState;
      state.background = {0.25F, 0.5F, 0.125F};
      state.roi = RegionOfInterest{
          true, region.shape, region.centre, region.halfSize, glm::dvec3(0.0), false};
      const ReferenceImage image = renderScene(scene, state, v);
      Mismatches mismatches;
      int missing = 0, hitting = 0;
      forEachPixel(v, [&](int x, int y) {
        const PixelRay ray = v.ray(x, y);
        const Chord roi =
            region.shape == RoiShape::Box
                ? boxChord(ray, region.centre - region.halfSize, region.centre + region.halfSize)
                : ellipsoidChord(ray, region.centre, region.halfSize);
        const double length =
            intersect(boxChord(ray, {-30.0, -20.0, -30.0}, {30.0, 20.0, 30.0}), roi).length();
        const double a = 1.0 - std::pow(1.0 - static_cast<double>(alpha), length);
        const glm::dvec3 expected = onBackground({a, a, a, a}, state.background);
        const glm::dvec3& got = image.color[v.index(x, y)];
        mismatches.require(maxAbs(got, expected) <= 1e-9,
                           [&] { return describe("ROI", x, y, got, expected); });
        if (roi.length() == 0.0) {
          mismatches.require(got == glm::dvec3(state.background), [&] {
            return describe("off the ROI", x, y, got, glm::dvec3(state.background));
          });
          ++missing;
        } else if (length > 0.0) {
          ++hitting;
        }
      });
      QVERIFY2(mismatches.none(), mismatches.summary().c_str());
      QVERIFY(missing > 200);
      QVERIFY(hitting > 100);
    }
  }

  // With "clip meshes", fragments outside the ROI disappear: a thin box around the middle plane
  // keeps only that one; a ball of radius 15 mm keeps the crossings within 15 mm of the centre,
  // of any plane. Without the option the ROI leaves the meshes alone.
  void roiClipsMeshesOnlyWhenAsked() {
    const Case scene = test::colouredPlanes(0.4F);
    const View v = viewOf(scene, test::frontCamera(150.0), kSize);
    struct Region {
      RoiShape shape;
      glm::dvec3 halfSize;
    };
    for (const Region region :
         {Region{RoiShape::Box, {50.0, 5.0, 50.0}}, Region{RoiShape::Sphere, {15.0, 15.0, 15.0}}}) {
      for (const bool clip : {true, false}) {
        VisualState state = scene.visualState;
        state.background = {0.1F, 0.2F, 0.3F};
        state.roi = RegionOfInterest{
            true, region.shape, glm::dvec3(0.0), region.halfSize, glm::dvec3(0.0), clip};
        const ReferenceImage image = renderScene(scene, state, v);
        Mismatches mismatches;
        int clipped = 0;
        forEachPixel(v, [&](int x, int y) {
          const PixelRay ray = v.ray(x, y);
          glm::dvec4 accumulated(0.0);
          std::uint32_t count = 0;
          bool lost = false;
          for (std::size_t i = 0; i < 3; ++i) {
            const double planeY = -10.0 + 10.0 * static_cast<double>(i);
            const glm::dvec3 p = ray.at((planeY - ray.origin.y) / ray.direction.y);
            const double margin = 30.0 - std::max(std::abs(p.x), std::abs(p.z));
            const glm::dvec3 unit = p / region.halfSize;
            const double roiMargin =
                region.shape == RoiShape::Box
                    ? 1.0 - std::max({std::abs(unit.x), std::abs(unit.y), std::abs(unit.z)})
                    : 1.0 - glm::dot(unit, unit);
            if (std::abs(margin) < 1e-6 || (clip && std::abs(roiMargin) < 1e-9)) return;
            if (margin < 0.0) continue;
            if (clip && roiMargin < 0.0) {
              lost = true;
              continue;
            }
            ++count;
            over(accumulated, headlit(state.segments[i].color, state.segments[i].opacity,
                                      std::abs(ray.direction.y)));
          }
          const std::size_t i = v.index(x, y);
          mismatches.require(image.fragmentCounts[i] == count, [&] {
            return describeCount("clip", x, y, image.fragmentCounts[i], count);
          });
          const glm::dvec3 expected = onBackground(accumulated, state.background);
          mismatches.require(maxAbs(image.color[i], expected) <= 1e-12,
                             [&] { return describe("clip", x, y, image.color[i], expected); });
          if (lost) ++clipped;
        });
        QVERIFY2(mismatches.none(), mismatches.summary().c_str());
        if (clip) QVERIFY(clipped > 200);
      }
    }
  }

  // docs/rendering.md: fragments are sorted by (t, colour bits), so two surfaces at exactly the
  // same depth (coincident faces of two segments, as neighbouring labels produce) are taken in an
  // order that does not depend on the draw order, as the GPU's list sort does. Two coincident
  // quads, red and blue, in both orders of the case's segments: the same image to the last bit,
  // in the order of the RGBA8 keys (packUnorm4x8, red in the low byte, compared as integers), and
  // two fragments per ray, also on the rays through the shared diagonal (x = y + 8 at 64 x 48),
  // where each quad is met by both its triangles.
  void equalDepthsDoNotDependOnDrawOrder() {
    const glm::vec3 red{1.0F, 0.0F, 0.0F};
    const glm::vec3 blue{0.0F, 0.0F, 1.0F};
    const auto twoQuads = [](const glm::vec3& first, const glm::vec3& second) {
      Case scene;
      scene.name = "coincident";
      for (const glm::vec3& colour : {first, second}) {
        test::addSegment(scene, "quad",
                         test::quadMesh({0.0, 0.0, 0.0}, {30.0, 0.0, 0.0}, {0.0, 0.0, 30.0}),
                         colour, 0.5F);
      }
      scene.visualState.renderMode = RenderMode::MeshesOnly;
      return scene;
    };
    const auto key = [](const glm::dvec4& rgba) {
      std::uint32_t packed = 0;
      for (int channel = 3; channel >= 0; --channel) {
        packed = (packed << 8U) | static_cast<std::uint32_t>(std::lround(rgba[channel] * 255.0));
      }
      return packed;
    };
    const Case redFirst = twoQuads(red, blue);
    const Case blueFirst = twoQuads(blue, red);
    const View v = viewOf(redFirst, test::frontCamera(150.0), kSize);
    const ReferenceImage a = renderScene(redFirst, redFirst.visualState, v);
    const ReferenceImage b = renderScene(blueFirst, blueFirst.visualState, v);
    Mismatches mismatches;
    int inside = 0;
    forEachPixel(v, [&](int x, int y) {
      const PixelRay ray = v.ray(x, y);
      const glm::dvec3 p = ray.at(-ray.origin.y / ray.direction.y);
      const double margin = 30.0 - std::max(std::abs(p.x), std::abs(p.z));
      if (std::abs(margin) < 1e-6) return;
      const std::size_t i = v.index(x, y);
      mismatches.require(a.color[i] == b.color[i],
                         [&] { return describe("draw order", x, y, a.color[i], b.color[i]); });
      const std::uint32_t count = margin > 0.0 ? 2U : 0U;
      mismatches.require(a.fragmentCounts[i] == count && b.fragmentCounts[i] == count, [&] {
        return describeCount("coincident", x, y, a.fragmentCounts[i], count);
      });
      if (margin < 0.0) return;
      ++inside;
      const double c = std::abs(ray.direction.y);
      glm::dvec4 front = headlit(red, 0.5F, c);
      glm::dvec4 back = headlit(blue, 0.5F, c);
      if (key(back) < key(front)) std::swap(front, back);
      glm::dvec4 accumulated(0.0);
      over(accumulated, front);
      over(accumulated, back);
      const glm::dvec3 expected = onBackground(accumulated, redFirst.visualState.background);
      mismatches.require(maxAbs(a.color[i], expected) <= 1e-12,
                         [&] { return describe("key order", x, y, a.color[i], expected); });
    });
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(inside > 500);
  }
};

QTEST_GUILESS_MAIN(ReferenceRendererTest)
#include "ReferenceRendererTest.moc"
