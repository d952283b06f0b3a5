#include "model/PieceSizer.h"

#include <algorithm>
#include <cmath>

namespace diaphane {
namespace {

// The cost per unit is the highest seen lately rather than the mean, so that one cheap piece
// does not make the next one overrun its slice; each piece lets the estimate fall by this
// factor towards what it measured. (Callers cut uneven work so that pieces cost alike: the
// resolve takes its tiles in a scattered order.)
constexpr double kDecayPerPiece = 0.9;

}  // namespace

std::uint64_t PieceSizer::units(double sliceMs, std::uint64_t left) const {
  if (left == 0) return 0;
  if (!std::isfinite(sliceMs)) return left;
  double wanted = static_cast<double>(firstPiece_);
  if (msPerUnit_) wanted = *msPerUnit_ > 0.0 ? std::max(sliceMs, 0.0) / *msPerUnit_ : 1e18;
  const double bounded = std::clamp(std::floor(wanted), 1.0, static_cast<double>(left));
  return static_cast<std::uint64_t>(bounded);
}

void PieceSizer::record(std::uint64_t units, double milliseconds) {
  if (units == 0 || !(milliseconds > 0.0) || !std::isfinite(milliseconds)) return;
  const double cost = milliseconds / static_cast<double>(units);
  msPerUnit_ = msPerUnit_ ? std::max(cost, kDecayPerPiece * *msPerUnit_) : cost;
}

}  // namespace diaphane
