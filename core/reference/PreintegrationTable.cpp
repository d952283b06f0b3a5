#include "reference/PreintegrationTable.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "reference/Compositing.h"

namespace diaphane::reference {
namespace {

void over(glm::dvec4& accumulated, const glm::dvec4& premultiplied) {
  Compositing::over(accumulated, premultiplied);
}

}  // namespace

PreintegrationTable::PreintegrationTable(const ClassificationLut& lut, double stepMm, int cells)
    : lut_(lut),
      stepMm_(stepMm),
      cells_(std::clamp(cells, 1, std::max(1, lut.entryCount() - 1))),
      cellHu_(lut.spacingHu() * (lut.entryCount() - 1) / cells_) {
  // At most one table entry of HU per sub-interval, so the piecewise linear table is resolved.
  subPerCell_ = (lut.entryCount() - 1 + cells_ - 1) / cells_;
  sampleSubIntervals();
  const auto layerSize = static_cast<std::size_t>(nodes()) * static_cast<std::size_t>(nodes());
  entries_.assign(layerSize * kLengths, glm::vec4(0.0F));
  for (int layer = 0; layer < kLengths; ++layer) buildLayer(layer);
  subIntervals_.clear();
  subIntervals_.shrink_to_fit();
}

double PreintegrationTable::lengthMm(int layer) const { return std::ldexp(stepMm_, -layer); }

// The classification at each sub-interval's middle, as extinction and straight colour: both
// are independent of the slope, so each slope only needs one exp per sub-interval.
void PreintegrationTable::sampleSubIntervals() {
  const int count = cells_ * subPerCell_;
  const double width = cellHu_ / subPerCell_;
  subIntervals_.resize(static_cast<std::size_t>(count));
  for (int g = 0; g < count; ++g) {
    const glm::dvec4 sample = lut_.sample(firstHu() + (g + 0.5) * width);
    SubInterval& sub = subIntervals_[static_cast<std::size_t>(g)];
    if (sample.a <= 0.0) continue;
    sub.color = glm::dvec3(sample) / sample.a;
    sub.logTransmittance =
        sample.a >= 1.0 ? -std::numeric_limits<double>::infinity() : std::log1p(-sample.a);
  }
}

// Each grid cell crossed with sub-intervals `subLengthMm` long: its transmittance and the
// colour it emits, front to back in both directions of HU.
std::vector<PreintegrationTable::Cell> PreintegrationTable::cellsAt(double subLengthMm) const {
  const double ratio = subLengthMm / lut_.unitDistanceMm();
  std::vector<Cell> cells(static_cast<std::size_t>(cells_));
  std::vector<double> alpha(static_cast<std::size_t>(subPerCell_));
  for (int m = 0; m < cells_; ++m) {
    const SubInterval* subs = &subIntervals_[static_cast<std::size_t>(m * subPerCell_)];
    for (int p = 0; p < subPerCell_; ++p) {
      const double log = subs[p].logTransmittance;
      alpha[static_cast<std::size_t>(p)] = log == 0.0 ? 0.0 : 1.0 - std::exp(log * ratio);
    }
    Cell& cell = cells[static_cast<std::size_t>(m)];
    double forward = 1.0;
    double backward = 1.0;
    for (int p = 0; p < subPerCell_; ++p) {
      const int q = subPerCell_ - 1 - p;
      cell.forwardColor += forward * alpha[static_cast<std::size_t>(p)] * subs[p].color;
      forward *= 1.0 - alpha[static_cast<std::size_t>(p)];
      cell.backwardColor += backward * alpha[static_cast<std::size_t>(q)] * subs[q].color;
      backward *= 1.0 - alpha[static_cast<std::size_t>(q)];
    }
    cell.transmittance = forward;
  }
  return cells;
}

// Along a diagonal of the grid (back - front = d nodes) every entry has the same slope, so it
// composes the same cells: the cells are computed once per diagonal.
void PreintegrationTable::buildLayer(int layer) {
  const double length = lengthMm(layer);
  const int n = nodes();
  const auto at = [&](int front, int back) -> glm::vec4& {
    return entries_[static_cast<std::size_t>((layer * n + back) * n + front)];
  };
  for (int i = 0; i < n; ++i) {
    at(i, i) = glm::vec4(midpoint(firstHu() + i * cellHu_, length));
  }
  for (int d = 1; d < n; ++d) {
    const std::vector<Cell> cells = cellsAt(length / (d * subPerCell_));
    for (int i = 0; i + d < n; ++i) {
      at(i, i + d) = glm::vec4(composed(cells, i, i + d));
      at(i + d, i) = glm::vec4(composed(cells, i + d, i));
    }
  }
}

glm::dvec4 PreintegrationTable::composed(const std::vector<Cell>& cells, int front,
                                         int back) const {
  glm::dvec3 color(0.0);
  double transmittance = 1.0;
  const int direction = back > front ? 1 : -1;
  for (int node = front; node != back && transmittance > 0.0; node += direction) {
    const Cell& cell = cells[static_cast<std::size_t>(direction > 0 ? node : node - 1)];
    color += transmittance * (direction > 0 ? cell.forwardColor : cell.backwardColor);
    transmittance *= cell.transmittance;
  }
  return {color, 1.0 - transmittance};
}

glm::dvec4 PreintegrationTable::midpoint(double hu, double partMm) const {
  return Compositing::correctOpacity(lut_.sample(hu), partMm, lut_.unitDistanceMm());
}

glm::dvec4 PreintegrationTable::node(int layer, int front, int back) const {
  const int n = nodes();
  return glm::dvec4(entries_[static_cast<std::size_t>((layer * n + back) * n + front)]);
}

glm::dvec4 PreintegrationTable::entry(int layer, double frontHu, double backHu) const {
  const double last = static_cast<double>(cells_);
  const double front = std::clamp((frontHu - firstHu()) / cellHu_, 0.0, last);
  const double back = std::clamp((backHu - firstHu()) / cellHu_, 0.0, last);
  const int i = std::min(static_cast<int>(front), cells_ - 1);
  const int j = std::min(static_cast<int>(back), cells_ - 1);
  const double fi = front - i;
  const double fj = back - j;
  const glm::dvec4 low = glm::mix(node(layer, i, j), node(layer, i + 1, j), fi);
  const glm::dvec4 high = glm::mix(node(layer, i, j + 1), node(layer, i + 1, j + 1), fi);
  return glm::mix(low, high, fj);
}

glm::dvec4 PreintegrationTable::piece(double frontHu, double backHu, double pieceMm) const {
  if (!(pieceMm > 0.0)) return glm::dvec4(0.0);
  const double change = backHu - frontHu;
  if (std::abs(change) < cellHu_) return midpoint(0.5 * (frontHu + backHu), pieceMm);
  // Outside the window every HU is transparent: only the part inside it is integrated.
  const double toLow = (firstHu() - frontHu) / change;
  const double toHigh = (lut_.lastHu() - frontHu) / change;
  const double from = std::max(0.0, std::min(toLow, toHigh));
  const double to = std::min(1.0, std::max(toLow, toHigh));
  if (!(to > from)) return glm::dvec4(0.0);
  return decomposed(frontHu + from * change, change / pieceMm, (to - from) * pieceMm);
}

glm::dvec4 PreintegrationTable::decomposed(double frontHu, double huPerMm, double partMm) const {
  glm::dvec4 result(0.0);
  double rest = partMm;
  double hu = frontHu;
  for (int layer = 0; layer < kLengths; ++layer) {
    const double length = lengthMm(layer);
    const int most = layer == 0 ? kMaxWholeSteps : 1;
    for (int taken = 0; taken < most && rest >= length * (1.0 - kLengthTolerance); ++taken) {
      const double part = std::min(rest, length);
      over(result, entry(layer, hu, hu + huPerMm * part));
      hu += huPerMm * part;
      rest -= part;
    }
  }
  // The remainder from the shortest table, over the same HU at the remainder's length: the
  // optical depth of a HU range is proportional to the length it is spread over, so the
  // opacity correction makes its opacity exact; its colour keeps the longer piece's weighting.
  const double shortest = lengthMm(kLengths - 1);
  if (rest > kLengthTolerance * shortest) {
    over(result,
         Compositing::correctOpacity(entry(kLengths - 1, hu, hu + huPerMm * rest), rest, shortest));
  }
  return result;
}

bool PreintegrationTable::transparentBetween(double lowHu, double highHu) const {
  return lut_.transparentBetween(lowHu - cellHu_, highHu + cellHu_);
}

}  // namespace diaphane::reference
