#include "render/GpuScene.h"

#include <algorithm>

#include "geometry/VolumeDownsampler.h"

namespace diaphane::render {
namespace {
constexpr std::size_t kUploadSlabVoxels = std::size_t{1} << 22;  // 16 MiB of float per slab
constexpr std::uint64_t kMiB = 1U << 20U;

std::string mebibytes(std::uint64_t bytes) { return std::to_string((bytes + kMiB - 1) / kMiB); }

}  // namespace

GpuScene::GpuScene(QOpenGLFunctions_4_5_Core& gl, GpuMemoryCheck& memory)
    : gl_(gl), memory_(memory) {}

void GpuScene::releaseVolume() {
  volumeTexture_.reset();
  brickTexture_.reset();
  brickRanges_.reset();
  contributingBrickFraction_ = 1.0;
  dimensions_ = glm::ivec3(0);
  patientToIndex_ = glm::dmat4(1.0);
  spacing_ = glm::dvec3(1.0);
  textureBytes_ = 0;
}

void GpuScene::release() {
  releaseVolume();
  resampling_.reset();
  vertexArray_.reset();
  vertexBuffer_.reset();
  indexBuffer_.reset();
  segments_.clear();
  meshBytes_ = 0;
}

bool GpuScene::upload(const Case& shownCase, VolumeTextureLimits limits) {
  release();
  error_.clear();
  if (shownCase.volume) uploadVolume(*shownCase.volume, limits);
  uploadMeshes(shownCase.segments);
  return error_.empty();
}

void GpuScene::uploadVolume(const Volume& volume, VolumeTextureLimits limits) {
  const glm::ivec3 size = volume.dimensions();
  const glm::ivec3 fitting = VolumeDownsampler::fittingDimensions(size, limits.max3dTextureSize,
                                                                  limits.maxBytes / sizeof(float));
  if (fitting != size) {
    // Shown faithfully at a coarser grid rather than not at all: each texel the mean of the
    // voxels it covers, over the same patient box.
    resampling_ = VolumeResampling{size, fitting};
    const Volume resampled = VolumeDownsampler::downsample(volume, fitting);
    if (createVolumeTexture(resampled)) return;
  } else if (createVolumeTexture(volume)) {
    return;
  }
  const std::uint64_t bytes = static_cast<std::uint64_t>(fitting.x) *
                              static_cast<std::uint64_t>(fitting.y) *
                              static_cast<std::uint64_t>(fitting.z) * sizeof(float);
  error_ = "the GPU ran out of memory for the volume texture (" + mebibytes(bytes) + " MiB)";
  resampling_.reset();
}

// False, with nothing left allocated, when the GPU refused the storage.
bool GpuScene::createVolumeTexture(const Volume& volume) {
  const glm::ivec3 size = volume.dimensions();
  dimensions_ = size;
  patientToIndex_ = volume.patientToIndex();
  spacing_ = volume.spacing();
  volumeTexture_ = GlTexture::create(gl_, GL_TEXTURE_3D);
  // R32F holds every int16 HU exactly. A 16-bit normalized format cannot: SNORM maps both
  // -32768 and -32767 to -1, and UNORM with an offset loses about 0.004 HU near 0 HU to float
  // rounding. On llvmpipe R32F measured no slower than R16_SNORM (docs/benchmarks.md).
  gl_.glTextureStorage3D(volumeTexture_.id(), 1, GL_R32F, size.x, size.y, size.z);
  if (!memory_.succeeded(GpuResource::VolumeTexture, volume.voxelCount() * sizeof(float))) {
    releaseVolume();
    return false;
  }
  uploadSlabs(volume);
  gl_.glTextureParameteri(volumeTexture_.id(), GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  gl_.glTextureParameteri(volumeTexture_.id(), GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  for (const GLenum wrap :
       {GLenum{GL_TEXTURE_WRAP_S}, GLenum{GL_TEXTURE_WRAP_T}, GLenum{GL_TEXTURE_WRAP_R}}) {
    gl_.glTextureParameteri(volumeTexture_.id(), wrap, GL_CLAMP_TO_EDGE);
  }
  textureBytes_ = volume.voxelCount() * sizeof(float);
  createBrickTexture(volume);
  // The brick flags are small, but a GPU that refuses them cannot show the volume either.
  if (!memory_.succeeded(GpuResource::VolumeTexture, brickRanges_->brickCount())) {
    releaseVolume();
    return false;
  }
  return true;
}

void GpuScene::createBrickTexture(const Volume& volume) {
  brickRanges_.emplace(volume);
  const glm::ivec3 bricks = brickRanges_->bricks();
  brickTexture_ = GlTexture::create(gl_, GL_TEXTURE_3D);
  gl_.glTextureStorage3D(brickTexture_.id(), 1, GL_R8UI, bricks.x, bricks.y, bricks.z);
  gl_.glTextureParameteri(brickTexture_.id(), GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  gl_.glTextureParameteri(brickTexture_.id(), GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  textureBytes_ += brickRanges_->brickCount();
  // Until a classification says otherwise, every brick may contribute.
  const std::vector<std::uint8_t> all(brickRanges_->brickCount(), 1);
  uploadBrickFlags(all);
  occupiedBox_ =
      reference::OccupiedBrickBox::of(all, bricks, brickRanges_->brickSize(), dimensions());
}

void GpuScene::classifyBricks(const reference::ClassificationLut& table, double marginHu) {
  if (!brickRanges_) return;
  const std::vector<std::uint8_t> flags = brickRanges_->contributing(table, marginHu);
  uploadBrickFlags(flags);
  occupiedBox_ = reference::OccupiedBrickBox::of(flags, brickRanges_->bricks(),
                                                 brickRanges_->brickSize(), dimensions());
  const auto contributing =
      static_cast<double>(std::count(flags.begin(), flags.end(), std::uint8_t{1}));
  contributingBrickFraction_ =
      flags.empty() ? 1.0 : contributing / static_cast<double>(flags.size());
}

void GpuScene::uploadBrickFlags(const std::vector<std::uint8_t>& flags) {
  const glm::ivec3 bricks = brickRanges_->bricks();
  GLint alignment = 4;
  gl_.glGetIntegerv(GL_UNPACK_ALIGNMENT, &alignment);
  gl_.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);  // one byte a brick: rows are not 4-byte aligned
  gl_.glTextureSubImage3D(brickTexture_.id(), 0, 0, 0, 0, bricks.x, bricks.y, bricks.z,
                          GL_RED_INTEGER, GL_UNSIGNED_BYTE, flags.data());
  gl_.glPixelStorei(GL_UNPACK_ALIGNMENT, alignment);
}

void GpuScene::uploadSlabs(const Volume& volume) {
  // Converted to float a few slices at a time, so the upload never holds a float copy of
  // the whole volume. GL would normalise GL_SHORT data on the way into a float format.
  const glm::ivec3 size = volume.dimensions();
  const std::size_t sliceVoxels =
      static_cast<std::size_t>(size.x) * static_cast<std::size_t>(size.y);
  const int slicesPerSlab =
      std::max(1, static_cast<int>(kUploadSlabVoxels / std::max<std::size_t>(sliceVoxels, 1)));
  std::vector<float> slab;
  for (int firstSlice = 0; firstSlice < size.z; firstSlice += slicesPerSlab) {
    const int slices = std::min(slicesPerSlab, size.z - firstSlice);
    const auto begin =
        volume.voxels().begin() +
        static_cast<std::ptrdiff_t>(sliceVoxels * static_cast<std::size_t>(firstSlice));
    slab.assign(
        begin, begin + static_cast<std::ptrdiff_t>(sliceVoxels * static_cast<std::size_t>(slices)));
    gl_.glTextureSubImage3D(volumeTexture_.id(), 0, 0, 0, firstSlice, size.x, size.y, slices,
                            GL_RED, GL_FLOAT, slab.data());
  }
}

namespace {

// Appends `mesh` to the shared buffers (position and normal per vertex) and returns its range.
MeshRange appendMesh(const Mesh& mesh, double errorMm, std::vector<float>& vertices,
                     std::vector<std::uint32_t>& indices) {
  MeshRange range;
  range.baseVertex = static_cast<GLint>(vertices.size() / 6);
  range.firstIndexByte = indices.size() * sizeof(std::uint32_t);
  range.indexCount = static_cast<GLsizei>(mesh.indices.size());
  range.errorMm = errorMm;
  for (std::size_t v = 0; v < mesh.positions.size(); ++v) {
    const glm::vec3 normal = v < mesh.normals.size() ? mesh.normals[v] : glm::vec3(0.0F);
    vertices.insert(vertices.end(), {mesh.positions[v].x, mesh.positions[v].y, mesh.positions[v].z,
                                     normal.x, normal.y, normal.z});
  }
  indices.insert(indices.end(), mesh.indices.begin(), mesh.indices.end());
  return range;
}

}  // namespace

void GpuScene::uploadMeshes(const std::vector<Segment>& segments) {
  std::vector<float> vertices;
  std::vector<std::uint32_t> indices;
  for (const Segment& segment : segments) {
    SegmentRange range;
    if (segment.mesh) {
      range.bounds = segment.mesh->bounds();
      range.levels.push_back(appendMesh(*segment.mesh, 0.0, vertices, indices));
      for (const MeshLevel& level : segment.levels) {
        if (level.mesh)
          range.levels.push_back(appendMesh(*level.mesh, level.errorMm, vertices, indices));
      }
    }
    segments_.push_back(range);
  }
  vertexArray_ = GlVertexArray::create(gl_);
  vertexBuffer_ = GlBuffer::create(gl_);
  indexBuffer_ = GlBuffer::create(gl_);
  // Never a zero-sized store: a case may have no meshes.
  gl_.glNamedBufferData(
      vertexBuffer_.id(),
      static_cast<GLsizei>(std::max<std::size_t>(vertices.size(), 6) * sizeof(float)),
      vertices.empty() ? nullptr : vertices.data(), GL_STATIC_DRAW);
  gl_.glNamedBufferData(
      indexBuffer_.id(),
      static_cast<GLsizei>(std::max<std::size_t>(indices.size(), 3) * sizeof(std::uint32_t)),
      indices.empty() ? nullptr : indices.data(), GL_STATIC_DRAW);
  gl_.glVertexArrayVertexBuffer(vertexArray_.id(), 0, vertexBuffer_.id(), 0,
                                static_cast<GLsizei>(6 * sizeof(float)));
  gl_.glVertexArrayElementBuffer(vertexArray_.id(), indexBuffer_.id());
  for (GLuint attribute = 0; attribute < 2; ++attribute) {
    gl_.glEnableVertexArrayAttrib(vertexArray_.id(), attribute);
    gl_.glVertexArrayAttribFormat(vertexArray_.id(), attribute, 3, GL_FLOAT, GL_FALSE,
                                  attribute * 3 * sizeof(float));
    gl_.glVertexArrayAttribBinding(vertexArray_.id(), attribute, 0);
  }
  meshBytes_ = vertices.size() * sizeof(float) + indices.size() * sizeof(std::uint32_t);
}

void GpuScene::drawTriangles(std::size_t segment, std::size_t level, std::uint64_t firstTriangle,
                             std::uint64_t count) const {
  const MeshRange& range = segments_[segment].levels[level];
  const std::uint64_t firstByte = range.firstIndexByte + firstTriangle * 3U * sizeof(std::uint32_t);
  gl_.glDrawElementsBaseVertex(GL_TRIANGLES, static_cast<GLsizei>(count * 3U), GL_UNSIGNED_INT,
                               reinterpret_cast<const void*>(firstByte), range.baseVertex);
}

}  // namespace diaphane::render
