#pragma once
// The case's data on the GPU, uploaded once by `upload` and never again for a change of the
// visual state: the volume as a 3D texture holding HU exactly (R32F), and all
// segment meshes, with their coarser levels, in one vertex buffer (position + normal) and one
// index buffer, with each segment's ranges. Beside the volume, its per-brick value range (built
// once) and which bricks can contribute under the current classification (an R8UI 3D texture, one
// texel per brick, rewritten by `classifyBricks` whenever the classification changes).
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <glm/glm.hpp>
#include <optional>
#include <string>
#include <vector>

#include "model/Case.h"
#include "reference/BrickValueRange.h"
#include "reference/ClassificationLut.h"
#include "reference/OccupiedBrickBox.h"
#include "render/GlObject.h"
#include "render/GpuMemoryCheck.h"
#include "render/SegmentRange.h"
#include "render/VolumeResampling.h"
#include "render/VolumeTextureLimits.h"

namespace diaphane::render {

class GpuScene {
 public:
  // Allocations are checked through `memory`, which must outlive the scene.
  GpuScene(QOpenGLFunctions_4_5_Core& gl, GpuMemoryCheck& memory);

  // Returns false (and sets error()) when the GPU refused the volume texture (GL_OUT_OF_MEMORY,
  // see `memory`): the scene then has no volume. The meshes are uploaded in any case.
  bool upload(const Case& shownCase, VolumeTextureLimits limits);
  // Set when the uploaded volume is a resampled copy of the case's.
  [[nodiscard]] const std::optional<VolumeResampling>& resampling() const { return resampling_; }

  [[nodiscard]] bool hasVolume() const { return static_cast<bool>(volumeTexture_); }
  [[nodiscard]] GLuint volumeTexture() const { return volumeTexture_.id(); }
  [[nodiscard]] glm::ivec3 dimensions() const { return dimensions_; }
  [[nodiscard]] const glm::dmat4& patientToIndex() const { return patientToIndex_; }
  [[nodiscard]] glm::dvec3 spacing() const { return spacing_; }
  [[nodiscard]] const std::vector<SegmentRange>& segments() const { return segments_; }
  [[nodiscard]] GLuint vertexArray() const { return vertexArray_.id(); }
  [[nodiscard]] std::uint64_t triangleCount(std::size_t segment, std::size_t level) const {
    return static_cast<std::uint64_t>(segments_[segment].levels[level].indexCount) / 3U;
  }
  // Draws `count` of a segment level's triangles from `firstTriangle` on; the vertex array must
  // be bound.
  void drawTriangles(std::size_t segment, std::size_t level, std::uint64_t firstTriangle,
                     std::uint64_t count) const;
  [[nodiscard]] std::uint64_t textureBytes() const { return textureBytes_; }

  // Marks, per brick, whether any sample in it may be visible under this table.
  void classifyBricks(const reference::ClassificationLut& table, double marginHu = 0.0);
  [[nodiscard]] GLuint brickTexture() const { return brickTexture_.id(); }
  [[nodiscard]] int brickSize() const { return brickRanges_ ? brickRanges_->brickSize() : 1; }
  // The share of bricks that may contribute after the last classifyBricks; 1 before it.
  [[nodiscard]] double contributingBrickFraction() const { return contributingBrickFraction_; }
  // The box of the bricks that may contribute after the last classifyBricks; before it, a box
  // around the whole volume (empty without a volume).
  [[nodiscard]] const reference::OccupiedBrickBox& occupiedBox() const { return occupiedBox_; }
  [[nodiscard]] std::uint64_t meshBytes() const { return meshBytes_; }
  [[nodiscard]] const std::string& error() const { return error_; }

 private:
  void uploadVolume(const Volume& volume, VolumeTextureLimits limits);
  [[nodiscard]] bool createVolumeTexture(const Volume& volume);
  void releaseVolume();
  void uploadSlabs(const Volume& volume);
  void createBrickTexture(const Volume& volume);
  void uploadBrickFlags(const std::vector<std::uint8_t>& flags);
  void uploadMeshes(const std::vector<Segment>& segments);
  void release();

  QOpenGLFunctions_4_5_Core& gl_;
  GpuMemoryCheck& memory_;
  std::optional<VolumeResampling> resampling_;
  GlTexture volumeTexture_;
  GlTexture brickTexture_;
  std::optional<reference::BrickValueRange> brickRanges_;
  double contributingBrickFraction_ = 1.0;
  reference::OccupiedBrickBox occupiedBox_;
  GlVertexArray vertexArray_;
  GlBuffer vertexBuffer_;
  GlBuffer indexBuffer_;
  glm::ivec3 dimensions_{0};
  glm::dmat4 patientToIndex_{1.0};
  glm::dvec3 spacing_{1.0};
  std::vector<SegmentRange> segments_;
  std::uint64_t textureBytes_ = 0;
  std::uint64_t meshBytes_ = 0;
  std::string error_;
};

}  // namespace diaphane::render
