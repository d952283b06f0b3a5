// The triangle BVH (core/reference/TriangleBvh) against brute force: every crossing found, and
// a ray through a shared edge counted once. Random inputs come from fixed seeds.
#include <QtTest>
#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "BruteForceCrossings.h"
#include "LargestDifference.h"
#include "Mismatches.h"
#include "NumberText.h"
#include "SyntheticScenes.h"
#include "reference/PixelRay.h"
#include "reference/TriangleBvh.h"

using namespace diaphane;
using namespace diaphane::reference;

namespace {

using test::Mismatches;

PixelRay makeRay(const glm::dvec3& origin, const glm::dvec3& direction, double farT = 1000.0) {
  return PixelRay::along(origin, direction, farT);
}

using test::Crossing;

std::vector<Crossing> bruteForce(const std::vector<const Mesh*>& meshes,
                                 const std::vector<bool>& drawn, const PixelRay& ray, double tMin,
                                 double tMax, bool& ambiguous) {
  return test::bruteForceCrossings(meshes, drawn, ray, tMin, tMax, ambiguous);
}

}  // namespace

class TriangleBvhTest : public QObject {
  Q_OBJECT
 private slots:
  // All hits of random rays (many from inside, some along the axes, where the box test divides
  // by zero) against brute force over every triangle of two overlapping spheres and a quad:
  // the same crossings, depths to 1e-9 mm, segments, and normals to 1e-9. Rays within 1e-9 of a
  // triangle edge are skipped (the two formulas may round the inclusive test differently), but
  // must be rare. Undrawn segments and hits outside [tMin, tMax] are left out.
  void bvhFindsEveryHit() {
    const Mesh big = test::sphereMesh({0.0, 0.0, 0.0}, 20.0, 3);
    const Mesh small = test::sphereMesh({10.0, 5.0, 0.0}, 12.0, 2);
    const Mesh quad = test::quadMesh({0.0, 3.0, 0.0}, {25.0, 0.0, 0.0}, {0.0, 4.0, 25.0});
    const std::vector<const Mesh*> meshes{&big, &small, &quad};
    const TriangleBvh bvh(meshes);
    QCOMPARE(bvh.triangleCount(),
             big.triangleCount() + small.triangleCount() + quad.triangleCount());
    std::mt19937_64 random(5);
    std::uniform_real_distribution<double> coordinate(-40.0, 40.0);
    std::normal_distribution<double> gaussian;
    Mismatches mismatches;
    int skipped = 0, hitting = 0, total = 0;
    for (int r = 0; r < 3000; ++r) {
      const glm::dvec3 origin(coordinate(random), coordinate(random), coordinate(random));
      glm::dvec3 direction(gaussian(random), gaussian(random), gaussian(random));
      if (r % 10 == 0) {  // along an axis
        direction = glm::dvec3(0.0);
        direction[r / 10 % 3] = (r / 30) % 2 == 0 ? 1.0 : -1.0;
      } else if (r % 3 == 0) {  // roughly at the centre, so that most of these hit
        direction =
            -origin + glm::dvec3(gaussian(random), gaussian(random), gaussian(random)) * 5.0;
      }
      const PixelRay ray = makeRay(origin, direction, 200.0);
      std::vector<bool> drawn{true, r % 4 != 0, true};
      const double tMin = r % 5 == 0 ? 20.0 : 0.0;
      const double tMax = r % 7 == 0 ? 45.0 : ray.farT;
      bool ambiguous = false;
      const std::vector<Crossing> expected = bruteForce(meshes, drawn, ray, tMin, tMax, ambiguous);
      if (ambiguous) {
        ++skipped;
        continue;
      }
      ++total;
      std::vector<RayHit> hits;
      bvh.intersectAll(ray, tMin, tMax, drawn, hits);
      if (!hits.empty()) ++hitting;
      mismatches.require(hits.size() == expected.size(), [&] {
        return test::numberText("ray %g: %g hits, brute force %g", r,
                                static_cast<double>(hits.size()),
                                static_cast<double>(expected.size()));
      });
      for (std::size_t k = 0; k < std::min(hits.size(), expected.size()); ++k) {
        mismatches.require(
            std::abs(hits[k].t - expected[k].t) <= 1e-9 && hits[k].segment == expected[k].segment &&
                test::largestDifference(hits[k].normal, expected[k].normal) <= 1e-9,
            [&] {
              return test::numberText("ray %g hit %g: t %.15g, expected %.15g", r,
                                      static_cast<double>(k), hits[k].t, expected[k].t);
            });
        mismatches.require(k == 0 || hits[k - 1].t <= hits[k].t,
                           [&] { return test::numberText("ray %g: hits out of order", r); });
      }
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
    QVERIFY(skipped < 30);
    QVERIFY(hitting > 1000);
    QVERIFY(total > 2900);
  }

  // A ray through an edge shared by two triangles, or a vertex shared by six, is one crossing:
  // the quad's diagonal at several points (perpendicular and oblique rays), the pole vertices
  // of an icosphere (on the y axis, see the reference renderer test), and two coincident quads
  // of two segments, each crossed on its diagonal: one crossing per segment, two in all.
  void sharedEdgeCountsOnce() {
    const Mesh quad = test::quadMesh({0.0, 0.0, 0.0}, {30.0, 0.0, 0.0}, {0.0, 0.0, 30.0});
    const TriangleBvh single({&quad});
    for (const double f : {0.1, 0.25, 0.5, 0.77}) {
      const glm::dvec3 onDiagonal = glm::dvec3(-30.0, 0.0, -30.0) + f * glm::dvec3(60.0, 0.0, 60.0);
      for (const glm::dvec3& from :
           {glm::dvec3(0, -100, 0), glm::dvec3(13, -100, -7), glm::dvec3(-40, 80, 25)}) {
        const glm::dvec3 origin = onDiagonal + from;
        std::vector<RayHit> hits;
        single.intersectAll(makeRay(origin, onDiagonal - origin), 0.0, 1000.0, {true}, hits);
        QVERIFY2(hits.size() == 1, test::numberText("%g hits on the diagonal at %g",
                                                    static_cast<double>(hits.size()), f)
                                       .c_str());
      }
    }
    const Mesh sphere = test::sphereMesh({0.0, 0.0, 0.0}, 12.0, 3);
    const TriangleBvh ball({&sphere});
    std::vector<RayHit> hits;
    ball.intersectAll(makeRay({0, -100, 0}, {0, 1, 0}), 0.0, 1000.0, {true}, hits);
    QCOMPARE(hits.size(), std::size_t{2});
    QVERIFY(std::abs(hits[0].t - 88.0) < 1e-9 && std::abs(hits[1].t - 112.0) < 1e-9);
    // Through the midpoint of each edge of the first 20 triangles, from outside along the radius.
    for (std::size_t t = 0; t < 60; t += 3) {
      for (int e = 0; e < 3; ++e) {
        const glm::dvec3 a(sphere.positions[sphere.indices[t + static_cast<std::size_t>(e)]]);
        const glm::dvec3 b(
            sphere.positions[sphere.indices[t + static_cast<std::size_t>((e + 1) % 3)]]);
        const glm::dvec3 midpoint = 0.5 * (a + b);
        hits.clear();
        ball.intersectAll(makeRay(midpoint * 5.0, -midpoint), 0.0, 1000.0, {true}, hits);
        QVERIFY2(hits.size() == 2, test::numberText("%g hits through an edge midpoint",
                                                    static_cast<double>(hits.size()))
                                       .c_str());
      }
    }
    // Two segments with the same tilted quad: along its diagonal every ray meets both triangles
    // of both segments at (nearly) one depth; each segment must count once.
    const Mesh tilted = test::quadMesh({1.3, 2.1, -0.7}, {30.0, 5.0, 3.0}, {-2.0, 4.0, 28.0});
    const TriangleBvh coincident({&tilted, &tilted});
    const glm::dvec3 corner0(tilted.positions[0]);
    const glm::dvec3 corner2(tilted.positions[2]);
    std::mt19937_64 random(6);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    Mismatches mismatches;
    for (int r = 0; r < 500; ++r) {
      const glm::dvec3 onDiagonal = corner0 + unit(random) * (corner2 - corner0);
      const glm::dvec3 origin =
          onDiagonal + glm::dvec3(40.0 * unit(random) - 20.0, -100.0, 40.0 * unit(random) - 20.0);
      hits.clear();
      coincident.intersectAll(makeRay(origin, onDiagonal - origin), 0.0, 1000.0, {true, true},
                              hits);
      const bool ok = hits.size() == 2 && hits[0].segment != hits[1].segment;
      mismatches.require(ok, [&] {
        return test::numberText("%g hits on the coincident diagonal (ray %g)",
                                static_cast<double>(hits.size()), r);
      });
    }
    QVERIFY2(mismatches.none(), mismatches.summary().c_str());
  }
};

QTEST_GUILESS_MAIN(TriangleBvhTest)
#include "TriangleBvhTest.moc"
