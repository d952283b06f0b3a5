#include "io/dicom/DicomSliceGeometry.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>

#include "model/LoadError.h"

namespace diaphane {
namespace {

constexpr double kDuplicateTolerance = 1e-3;  // mm along the normal
constexpr double kSpacingTolerance = 0.01;    // mm: gaps varying less are one spacing
constexpr double kTiltThresholdDegrees = 0.01;
constexpr double kExactWeight = 1e-6;  // fraction of a gap: take the frame as is

std::string number(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%.4g", value);
  return text;
}

// A whole count that may be absurd (a hostile gap): digits while they are readable.
std::string wholeCount(double value) {
  char text[32];
  std::snprintf(text, sizeof text, value < 1e12 ? "%.0f" : "%.3g", value);
  return text;
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t middle = values.size() / 2;
  return values.size() % 2 == 1 ? values[middle] : 0.5 * (values[middle - 1] + values[middle]);
}

// Gaps that are a whole multiple of the typical one hold slices that are not there: how many,
// and where along the normal the first would be.
struct MissingSlices {
  int count = 0;
  double position = 0.0;
};

MissingSlices findMissingSlices(const std::vector<double>& distances, double typical) {
  MissingSlices missing;
  for (std::size_t k = 1; k < distances.size(); ++k) {
    const double gap = distances[k] - distances[k - 1];
    const double multiple = std::round(gap / typical);
    if (gap >= 1.5 * typical &&
        std::abs(gap - multiple * typical) <= kSpacingTolerance * multiple) {
      if (missing.count == 0) missing.position = distances[k - 1] + typical;
      missing.count += static_cast<int>(multiple) - 1;
    }
  }
  return missing;
}

}  // namespace

DicomSliceGeometry::DicomSliceGeometry(const std::vector<DicomFrameHeader>& frames,
                                       Diagnostics& diagnostics) {
  if (frames.empty()) throw LoadError(Diagnostic::of<DiagnosticCode::NoImageSeries>(""));
  sortAlongNormal(frames);
  checkDuplicates(frames);
  const std::string& file = frames[order_.front()].file->path;
  const double step = planSpacing(file, diagnostics);
  buildMatrix(frames, step, diagnostics);
}

// Slices are ordered by where they are, never by InstanceNumber or file name, which scanners
// and exporters do not keep consistent.
void DicomSliceGeometry::sortAlongNormal(const std::vector<DicomFrameHeader>& frames) {
  const glm::dvec3 normal = frames.front().normal();
  std::vector<double> distance(frames.size());
  for (std::size_t index = 0; index < frames.size(); ++index) {
    distance[index] = glm::dot(frames[index].position, normal);
  }
  order_.resize(frames.size());
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  std::stable_sort(order_.begin(), order_.end(),
                   [&](std::size_t a, std::size_t b) { return distance[a] < distance[b]; });
  distances_.clear();
  for (const std::size_t index : order_) distances_.push_back(distance[index]);
}

void DicomSliceGeometry::checkDuplicates(const std::vector<DicomFrameHeader>& frames) const {
  for (std::size_t k = 1; k < order_.size(); ++k) {
    if (distances_[k] - distances_[k - 1] < kDuplicateTolerance) {
      const DicomFrameHeader& second = frames[order_[k]];
      throw LoadError(Diagnostic::of<DiagnosticCode::DuplicateSlicePosition>(
          second.file->path, {"position", number(distances_[k])}));
    }
  }
}

// Returns the slice step along the normal, warning about irregular gaps.
double DicomSliceGeometry::planSpacing(const std::string& file, Diagnostics& diagnostics) {
  const std::size_t count = distances_.size();
  if (count == 1) {
    output_ = {DicomOutputSlice{}};
    return 0.0;
  }
  std::vector<double> gaps;
  for (std::size_t k = 1; k < count; ++k) gaps.push_back(distances_[k] - distances_[k - 1]);
  const auto [minGap, maxGap] = std::minmax_element(gaps.begin(), gaps.end());
  const double length = distances_.back() - distances_.front();
  if (*maxGap - *minGap <= kSpacingTolerance) {
    output_.clear();
    for (std::size_t k = 0; k < count; ++k) output_.push_back(DicomOutputSlice{k, k, 0.0});
    return length / static_cast<double>(count - 1);
  }
  // The Volume holds a regular grid only. Rather than pretend the slices are evenly spaced
  // (which misplaces anatomy), resample along the normal at the smallest gap, so no slice loses
  // resolution, interpolating linearly between the two neighbouring slices. The grid ends
  // exactly on the first and last slice. The limit comes first: it also bounds every gap's
  // multiple of the typical one below, which a hostile gap would push past an int.
  constexpr double kMaxResampledSlices = 100000.0;  // far beyond any scanner; stops hostile gaps
  if (length / *minGap > kMaxResampledSlices) {
    throw LoadError(Diagnostic::of<DiagnosticCode::SizeOverBudget>(
        file, {"what", "resampling the uneven slices"},
        {"size", wholeCount(length / *minGap) + " slices"},
        {"limit", wholeCount(kMaxResampledSlices) + " slices"}));
  }
  const MissingSlices missing = findMissingSlices(distances_, median(gaps));
  if (missing.count > 0) {
    diagnostics.warn(Diagnostic::of<DiagnosticCode::MissingSlices>(
        file, {"count", std::to_string(missing.count)}, {"position", number(missing.position)}));
  }
  const auto slices = static_cast<std::size_t>(std::llround(length / *minGap)) + 1;
  const double step = length / static_cast<double>(slices - 1);
  diagnostics.warn(Diagnostic::of<DiagnosticCode::UnevenSliceSpacing>(
      file, {"min", number(*minGap)}, {"max", number(*maxGap)}));
  planResampling(step);
  resampled_ = true;
  return step;
}

void DicomSliceGeometry::planResampling(double step) {
  const double length = distances_.back() - distances_.front();
  const auto slices = static_cast<std::size_t>(std::llround(length / step)) + 1;
  output_.clear();
  output_.reserve(slices);
  std::size_t lower = 0;
  for (std::size_t k = 0; k < slices; ++k) {
    const double target = distances_.front() + static_cast<double>(k) * step;
    while (lower + 2 < distances_.size() && distances_[lower + 1] <= target) ++lower;
    const double gap = distances_[lower + 1] - distances_[lower];
    const double weight = std::clamp((target - distances_[lower]) / gap, 0.0, 1.0);
    if (weight < kExactWeight) {
      output_.push_back(DicomOutputSlice{lower, lower, 0.0});
    } else if (weight > 1.0 - kExactWeight) {
      output_.push_back(DicomOutputSlice{lower + 1, lower + 1, 0.0});
    } else {
      output_.push_back(DicomOutputSlice{lower, lower + 1, weight});
    }
  }
}

void DicomSliceGeometry::buildMatrix(const std::vector<DicomFrameHeader>& frames, double step,
                                     Diagnostics& diagnostics) {
  const DicomFrameHeader& first = frames[order_.front()];
  const DicomFrameHeader& last = frames[order_.back()];
  const glm::dvec3 normal = first.normal();
  // The stacking direction, scaled to one mm along the normal. With gantry tilt it leaves the
  // normal; keeping it as the third column keeps every slice where the scanner put it.
  glm::dvec3 direction = normal;
  if (order_.size() > 1) {
    direction = (last.position - first.position) / (distances_.back() - distances_.front());
    const double angle =
        glm::degrees(std::acos(std::clamp(glm::dot(glm::normalize(direction), normal), -1.0, 1.0)));
    if (angle > kTiltThresholdDegrees) {
      diagnostics.warn(
          Diagnostic::of<DiagnosticCode::GantryTilt>(first.file->path, {"degrees", number(angle)}));
    }
  } else {
    step = first.sliceSpacingHint > 0.0 ? first.sliceSpacingHint : 1.0;
  }
  const auto& file = *first.file;
  dimensions_ = glm::ivec3(file.columns, file.rows, static_cast<int>(output_.size()));
  indexToPatient_ = glm::dmat4(1.0);
  indexToPatient_[0] = glm::dvec4(first.rowCosine * first.pixelSpacing[1], 0.0);
  indexToPatient_[1] = glm::dvec4(first.columnCosine * first.pixelSpacing[0], 0.0);
  indexToPatient_[2] = glm::dvec4(direction * step, 0.0);
  indexToPatient_[3] = glm::dvec4(first.position, 1.0);
}

}  // namespace diaphane
