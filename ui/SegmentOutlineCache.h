#pragma once
// The outlines of a case's segment meshes in one slice plane (MeshPlaneSection), kept until the
// plane moves along its normal, so that repaints (hover, crosshair, colour, visibility changes)
// only draw lines. Outlines are computed on first use, so hidden segments cost nothing.
#include <QLineF>
#include <optional>
#include <vector>

#include "geometry/SlicePlane.h"
#include "model/Mesh.h"

namespace diaphane {
class Case;
}

namespace diaphane::ui {

class SegmentOutlineCache {
 public:
  // Forgets everything and measures the meshes of `shownCase` (may be null).
  void reset(const Case* shownCase);
  [[nodiscard]] std::size_t size() const { return bounds_.size(); }
  // The outline of segment `index`, in the plane's 2D coordinates (mm).
  [[nodiscard]] const std::vector<QLineF>& lines(std::size_t index, const SlicePlane& plane);

 private:
  const Case* case_ = nullptr;
  std::vector<Bounds> bounds_;
  std::vector<std::optional<std::vector<QLineF>>> lines_;
  std::optional<double> position_;
  int orientation_ = -1;
};

}  // namespace diaphane::ui
