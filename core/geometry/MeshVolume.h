#pragma once
// The volume a triangle mesh encloses, for reports (`diaphane info`). Only a closed surface
// encloses a volume; a sum that is not finite (NaN or infinite coordinates) gives none either,
// so that no figure is ever printed from it. Triangles that face inward give the same volume
// as outward ones: the sign of the divergence sum says which way they face, not how much. A sum
// beyond the bounding box's volume cannot come from a surface that encloses one region once (it
// folds over itself, or holds overlapping shells): no figure either.
#include "model/Mesh.h"

namespace diaphane {

class MeshVolume {
 public:
  enum class Status { Measured, Empty, OpenSurface, NotFinite, Folded };

  static MeshVolume of(const Mesh& mesh);

  [[nodiscard]] Status status() const { return status_; }
  [[nodiscard]] bool measured() const { return status_ == Status::Measured; }
  // mm^3, never negative; 0 unless measured().
  [[nodiscard]] double cubicMillimetres() const { return mm3_; }
  // The triangles of the closed surface face inward (their signed volume is negative).
  [[nodiscard]] bool inwardFacing() const { return inward_; }
  // "measured", "empty", "open-surface", "not-finite", "folded": for JSON.
  [[nodiscard]] const char* statusName() const;

 private:
  MeshVolume(Status status, double mm3, bool inward)
      : status_(status), mm3_(mm3), inward_(inward) {}

  Status status_;
  double mm3_;
  bool inward_;
};

}  // namespace diaphane
