#pragma once
// Cuts work (triangles to draw, tiles of pixels to resolve) into pieces that each take about the
// time the caller can spare, from the measured cost per unit of the pieces before (the highest
// lately, falling by a tenth a piece): never guessed, so the first piece is a small one. With
// no limit on the time, a piece is all that is left.
#include <cstdint>
#include <optional>

namespace diaphane {

class PieceSizer {
 public:
  // `firstPiece`: the units of a piece before anything is measured.
  explicit PieceSizer(std::uint64_t firstPiece) : firstPiece_(firstPiece) {}

  // The units of the next piece for `sliceMs` (infinite: all), at least 1 and at most `left`.
  [[nodiscard]] std::uint64_t units(double sliceMs, std::uint64_t left) const;
  // What a piece of `units` cost; pieces that measured nothing (work queued on a GPU) teach
  // nothing.
  void record(std::uint64_t units, double milliseconds);
  [[nodiscard]] std::optional<double> msPerUnit() const { return msPerUnit_; }

 private:
  std::uint64_t firstPiece_;
  std::optional<double> msPerUnit_;
};

}  // namespace diaphane
