#pragma once
// Pre-integrated classification (docs/rendering.md, "Pre-integration"): what a piece of a ray
// looks like when its HU runs linearly from `frontHu` to `backHu` over its length, integrated
// exactly through the classification table rather than sampled once at the piece's midpoint.
//
// Tables over (front HU, back HU) on a grid of `cells` + 1 nodes across the window, one for
// each of the lengths step, step / 2, ..., step / 2^(kLengths - 1). Each entry is the
// emission-absorption integral of the per-HU RGBA of ClassificationLut (extinction
// -ln(1 - a) / unit, straight colour rgb / a) over the piece, composited front to back over
// sub-intervals of at most one table entry of HU. A piece of another length is composed of
// table lengths (binary decomposition, HU interpolated linearly at each cut) and a remainder
// shorter than step / 2^(kLengths - 1), taken from the shortest table with its opacity
// corrected to its length (exact in opacity, since a HU range's optical depth is proportional
// to the length it is spread over; the colour keeps the longer piece's weighting). A piece whose HU
// changes by less than one grid cell is classified at its midpoint from the full-resolution table:
// there the midpoint rule is already close, and the coarse grid would blur narrow features.
//
// Entries are float, as uploaded; `piece()` interpolates them in double exactly as
// snippets/preintegration.glsl does in float, so the two renderers cannot drift apart.
#include <glm/glm.hpp>
#include <vector>

#include "reference/ClassificationLut.h"

namespace diaphane::reference {

class PreintegrationTable {
 public:
  static constexpr int kDefaultCells = 256;
  static constexpr int kLengths = 5;
  // A part within this fraction of a table's length takes that table as it is, and a remainder
  // below it of the shortest length is left out, so that a whole step computed in float (a few
  // ulps off `stepMm`) is one lookup.
  static constexpr double kLengthTolerance = 1.0 / 4096.0;
  static constexpr int kMaxWholeSteps = 64;  // pieces longer than this many steps are cut short

  PreintegrationTable(const ClassificationLut& lut, double stepMm, int cells = kDefaultCells);

  [[nodiscard]] double firstHu() const { return lut_.firstHu(); }
  [[nodiscard]] double cellHu() const { return cellHu_; }
  [[nodiscard]] int cells() const { return cells_; }
  [[nodiscard]] int nodes() const { return cells_ + 1; }
  [[nodiscard]] double stepMm() const { return stepMm_; }
  [[nodiscard]] double lengthMm(int layer) const;
  [[nodiscard]] const ClassificationLut& lut() const { return lut_; }
  // Layer k, back node j, front node i at (k * nodes() + j) * nodes() + i: a 2D texture of
  // nodes() columns and kLengths * nodes() rows.
  [[nodiscard]] const std::vector<glm::vec4>& entries() const { return entries_; }

  // Premultiplied RGBA of a piece `pieceMm` long whose HU runs linearly from frontHu to backHu.
  [[nodiscard]] glm::dvec4 piece(double frontHu, double backHu, double pieceMm) const;
  // Bilinear interpolation of one layer's float entries.
  [[nodiscard]] glm::dvec4 entry(int layer, double frontHu, double backHu) const;
  // Whether every piece with both ends' HU in [lowHu, highHu] is transparent: the bilinear
  // lookup reads nodes up to one cell beyond the range.
  [[nodiscard]] bool transparentBetween(double lowHu, double highHu) const;

 private:
  struct SubInterval {
    glm::dvec3 color{0.0};          // straight
    double logTransmittance = 0.0;  // ln(1 - a) per unit distance
  };
  struct Cell {
    glm::dvec3 forwardColor{0.0};
    glm::dvec3 backwardColor{0.0};
    double transmittance = 1.0;
  };

  void sampleSubIntervals();
  [[nodiscard]] std::vector<Cell> cellsAt(double subLengthMm) const;
  void buildLayer(int layer);
  [[nodiscard]] glm::dvec4 composed(const std::vector<Cell>& cells, int front, int back) const;
  [[nodiscard]] glm::dvec4 decomposed(double frontHu, double huPerMm, double partMm) const;
  [[nodiscard]] glm::dvec4 midpoint(double hu, double partMm) const;
  [[nodiscard]] glm::dvec4 node(int layer, int front, int back) const;

  ClassificationLut lut_;
  double stepMm_;
  int cells_;
  double cellHu_;
  int subPerCell_ = 1;
  std::vector<SubInterval> subIntervals_;
  std::vector<glm::vec4> entries_;
};

}  // namespace diaphane::reference
