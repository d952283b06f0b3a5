#include "reference/SegmentPicker.h"

#include "reference/DrawnSegments.h"
#include "reference/PixelRay.h"
#include "reference/RayClipper.h"
#include "reference/TriangleBvh.h"

namespace diaphane::reference {
namespace {

std::vector<const Mesh*> meshesOf(const Case& shownCase) {
  std::vector<const Mesh*> meshes;
  meshes.reserve(shownCase.segments.size());
  for (const Segment& segment : shownCase.segments) meshes.push_back(segment.mesh.get());
  return meshes;
}

}  // namespace

SegmentPicker::SegmentPicker(const Case& shownCase)
    : case_(shownCase), bvh_(std::make_unique<TriangleBvh>(meshesOf(shownCase))) {}

SegmentPicker::~SegmentPicker() = default;

std::optional<SegmentPick> SegmentPicker::pick(const VisualState& state, glm::dvec2 pixel,
                                               glm::ivec2 viewport,
                                               const glm::dmat4& viewProjection) const {
  return nearestDrawn(state, PixelRay::through(pixel, viewport, glm::inverse(viewProjection)));
}

std::optional<SegmentPick> SegmentPicker::pickAlong(const VisualState& state,
                                                    const glm::dvec3& origin,
                                                    const glm::dvec3& direction,
                                                    double length) const {
  PixelRay ray;
  ray.origin = origin;
  ray.direction = glm::normalize(direction);
  ray.farT = length;
  return nearestDrawn(state, ray);
}

std::optional<SegmentPick> SegmentPicker::nearestDrawn(const VisualState& state,
                                                       const PixelRay& ray) const {
  std::vector<RayHit> hits;
  bvh_->intersectAll(ray, 0.0, ray.farT, drawnSegments(case_, state), hits);
  for (const RayHit& hit : hits) {
    const glm::dvec3 point = ray.at(hit.t);
    if (state.roi.clipMeshes && !RayClipper::insideRoi(point, state.roi)) continue;
    return SegmentPick{hit.segment, point};
  }
  return std::nullopt;
}

}  // namespace diaphane::reference
