#include "geometry/SliceReformatter.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace diaphane {

namespace {

constexpr float kOutside = std::numeric_limits<float>::quiet_NaN();

glm::dvec3 indexColumn(const Volume& volume, int axis) {
  return glm::dvec3(volume.indexToPatient()[axis]);
}

}  // namespace

SliceReformatter::SliceReformatter(const Volume& volume)
    : volume_(volume),
      patientToIndex_(volume.patientToIndex()),
      upper_(glm::dvec3(volume.dimensions()) - 1.0) {}

double SliceReformatter::defaultPixelSize() const {
  const glm::dvec3 spacing = volume_.spacing();
  const double smallest = std::min({spacing.x, spacing.y, spacing.z});
  return smallest > 0.0 ? smallest : 1.0;
}

Bounds SliceReformatter::volumeBox() const {
  Bounds box;
  if (volume_.voxelCount() == 0) return box;
  const glm::dvec3 high = upper_ + 0.5;
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 index((corner & 1) != 0 ? high.x : -0.5, (corner & 2) != 0 ? high.y : -0.5,
                           (corner & 4) != 0 ? high.z : -0.5);
    box.extend(volume_.toPatient(index));
  }
  return box;
}

SliceImage SliceReformatter::reformat(const SlicePlane& plane, double pixelSize) const {
  const double size = pixelSize > 0.0 ? pixelSize : defaultPixelSize();
  return reformat(plane, plane.extent(volumeBox()), size);
}

SliceImage SliceReformatter::reformat(const SlicePlane& plane, const PlaneRect& area,
                                      double pixelSize) const {
  SliceImage image;
  if (volume_.voxelCount() == 0 || area.empty() || !(pixelSize > 0.0)) return image;
  image.pixelSize = pixelSize;
  image.width = std::max(1, static_cast<int>(std::ceil(area.width() / pixelSize - 1e-9)));
  image.height = std::max(1, static_cast<int>(std::ceil(area.height() / pixelSize - 1e-9)));
  image.origin = area.min + pixelSize * 0.5;
  image.values.resize(static_cast<std::size_t>(image.width) *
                      static_cast<std::size_t>(image.height));
  // The map from pixel to index is affine: walk it incrementally instead of a matrix per pixel.
  const glm::dmat3 linear(patientToIndex_);
  const glm::dvec3 stepX = linear * (plane.right() * pixelSize);
  const glm::dvec3 stepY = linear * (plane.down() * pixelSize);
  const glm::dvec3 start =
      glm::dvec3(patientToIndex_ * glm::dvec4(plane.toPatient(image.origin), 1.0));
  for (int y = 0; y < image.height; ++y) {
    float* row =
        image.values.data() + static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width);
    fillRow(start + stepY * static_cast<double>(y), stepX, image.width, row);
  }
  return image;
}

void SliceReformatter::fillRow(const glm::dvec3& start, const glm::dvec3& step, int count,
                               float* row) const {
  for (int x = 0; x < count; ++x) {
    const glm::dvec3 index = start + step * static_cast<double>(x);
    row[x] = insideBox(index) ? interpolate(index) : kOutside;
  }
}

double SliceReformatter::sample(const glm::dvec3& patient) const {
  const glm::dvec3 index(patientToIndex_ * glm::dvec4(patient, 1.0));
  return insideBox(index) ? static_cast<double>(interpolate(index))
                          : std::numeric_limits<double>::quiet_NaN();
}

std::optional<std::int16_t> SliceReformatter::voxelValue(const glm::dvec3& patient) const {
  const glm::dvec3 index(patientToIndex_ * glm::dvec4(patient, 1.0));
  if (volume_.voxelCount() == 0 || !insideBox(index)) return std::nullopt;
  const glm::ivec3 voxel(glm::clamp(glm::round(index), glm::dvec3(0.0), upper_));
  return volume_.at(voxel.x, voxel.y, voxel.z);
}

bool SliceReformatter::insideBox(const glm::dvec3& index) const {
  // Half-open on the far side, so that neighbouring voxels never both claim a point.
  return index.x >= -0.5 && index.y >= -0.5 && index.z >= -0.5 && index.x < upper_.x + 0.5 &&
         index.y < upper_.y + 0.5 && index.z < upper_.z + 0.5;
}

float SliceReformatter::interpolate(const glm::dvec3& index) const {
  const glm::dvec3 clamped = glm::clamp(index, glm::dvec3(0.0), upper_);
  const glm::dvec3 base = glm::floor(clamped);
  const glm::dvec3 t = clamped - base;
  const glm::ivec3 i0(base);
  const glm::ivec3 i1 = glm::min(i0 + 1, glm::ivec3(upper_));
  const auto v = [this](int i, int j, int k) { return static_cast<double>(volume_.at(i, j, k)); };
  const double c00 = v(i0.x, i0.y, i0.z) * (1.0 - t.x) + v(i1.x, i0.y, i0.z) * t.x;
  const double c10 = v(i0.x, i1.y, i0.z) * (1.0 - t.x) + v(i1.x, i1.y, i0.z) * t.x;
  const double c01 = v(i0.x, i0.y, i1.z) * (1.0 - t.x) + v(i1.x, i0.y, i1.z) * t.x;
  const double c11 = v(i0.x, i1.y, i1.z) * (1.0 - t.x) + v(i1.x, i1.y, i1.z) * t.x;
  const double c0 = c00 * (1.0 - t.y) + c10 * t.y;
  const double c1 = c01 * (1.0 - t.y) + c11 * t.y;
  return static_cast<float>(c0 * (1.0 - t.z) + c1 * t.z);
}

double SliceReformatter::sliceStep(const glm::dvec3& normal) const {
  int best = 2;
  double bestAlignment = -1.0;
  for (int axis = 0; axis < 3; ++axis) {
    const glm::dvec3 column = indexColumn(volume_, axis);
    const double length = glm::length(column);
    if (length <= 0.0) continue;
    const double alignment = std::abs(glm::dot(column, normal)) / length;
    if (alignment > bestAlignment) {
      bestAlignment = alignment;
      best = axis;
    }
  }
  const double step = std::abs(glm::dot(indexColumn(volume_, best), normal));
  return step > 1e-9 ? step : defaultPixelSize();
}

SliceRange SliceReformatter::sliceRange(const glm::dvec3& normal) const {
  SliceRange range;
  if (volume_.voxelCount() == 0) return range;
  range.first = std::numeric_limits<double>::infinity();
  range.last = -std::numeric_limits<double>::infinity();
  for (int corner = 0; corner < 8; ++corner) {
    const glm::dvec3 index((corner & 1) != 0 ? upper_.x : 0.0, (corner & 2) != 0 ? upper_.y : 0.0,
                           (corner & 4) != 0 ? upper_.z : 0.0);
    const double position = glm::dot(normal, volume_.toPatient(index));
    range.first = std::min(range.first, position);
    range.last = std::max(range.last, position);
  }
  range.step = sliceStep(normal);
  range.count = static_cast<int>(std::round((range.last - range.first) / range.step)) + 1;
  return range;
}

}  // namespace diaphane
