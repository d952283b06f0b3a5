#pragma once
// Which segment is under a pixel of the 3D view: the nearest surface the frame draws along the
// pixel's ray (hidden, fully transparent and ROI-clipped surfaces cannot be picked), with the
// patient point where the ray meets it. Uses the same rays and BVH as the reference renderer, so
// a pick agrees with the image.
#include <memory>
#include <optional>

#include "model/Case.h"

namespace diaphane::reference {

class TriangleBvh;
struct PixelRay;

struct SegmentPick {
  std::size_t segment = 0;
  glm::dvec3 point{0.0};  // patient LPS mm
};

class SegmentPicker {
 public:
  // Builds the BVH over every segment of `shownCase`, which must outlive the picker.
  explicit SegmentPicker(const Case& shownCase);
  ~SegmentPicker();
  SegmentPicker(const SegmentPicker&) = delete;
  SegmentPicker& operator=(const SegmentPicker&) = delete;

  // `pixel` counts from the bottom-left of a `viewport` drawn with `viewProjection`.
  [[nodiscard]] std::optional<SegmentPick> pick(const VisualState& state, glm::dvec2 pixel,
                                                glm::ivec2 viewport,
                                                const glm::dmat4& viewProjection) const;
  // Along a ray from `origin` in `direction` (unit length, patient mm), up to `length` mm: a
  // headset controller's pointer.
  [[nodiscard]] std::optional<SegmentPick> pickAlong(const VisualState& state,
                                                     const glm::dvec3& origin,
                                                     const glm::dvec3& direction,
                                                     double length) const;

 private:
  [[nodiscard]] std::optional<SegmentPick> nearestDrawn(const VisualState& state,
                                                        const PixelRay& ray) const;

  const Case& case_;
  std::unique_ptr<TriangleBvh> bvh_;
};

}  // namespace diaphane::reference
