#include "ui/SegmentOutlineCache.h"

#include "geometry/MeshPlaneSection.h"
#include "model/Case.h"

namespace diaphane::ui {

void SegmentOutlineCache::reset(const Case* shownCase) {
  case_ = shownCase;
  bounds_.clear();
  lines_.clear();
  position_.reset();
  if (case_ == nullptr) return;
  for (const Segment& segment : case_->segments) {
    bounds_.push_back(segment.mesh ? segment.mesh->bounds() : Bounds{});
  }
  lines_.resize(bounds_.size());
}

const std::vector<QLineF>& SegmentOutlineCache::lines(std::size_t index, const SlicePlane& plane) {
  const int orientation = static_cast<int>(plane.orientation());
  if (position_ != plane.position() || orientation_ != orientation) {
    for (auto& cached : lines_) cached.reset();
    position_ = plane.position();
    orientation_ = orientation;
  }
  auto& cached = lines_.at(index);
  if (cached) return *cached;
  cached.emplace();
  const Segment& segment = case_->segments[index];
  if (!segment.mesh) return *cached;
  const auto sections = MeshPlaneSection::compute(*segment.mesh, plane, &bounds_[index]);
  cached->reserve(sections.size());
  for (const auto& s : sections) cached->emplace_back(s.a.x, s.a.y, s.b.x, s.b.y);
  return *cached;
}

}  // namespace diaphane::ui
