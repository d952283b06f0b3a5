#pragma once
// The node storage of the fragment lists (12 bytes a node) and the counter (one SSBO word,
// incremented with atomicAdd; llvmpipe's atomic_uint counters were 4x slower) that hands out
// nodes. One SSBO binding may hold at most GL_MAX_SHADER_STORAGE_BLOCK_SIZE bytes, so the
// storage is split over up to kMaxChunks buffers (bindings 1..4, see shaders/snippets/nodes.glsl).
// The counter keeps counting past the capacity: after a pass, `readCounter()` is the exact number
// of nodes the frame needed.
#include <QOpenGLFunctions_4_5_Core>
#include <array>
#include <cstdint>

namespace diaphane::render {

class NodeBuffer {
 public:
  static constexpr int kMaxChunks = 4;
  static constexpr std::uint64_t kNodeBytes = 12;

  NodeBuffer(QOpenGLFunctions_4_5_Core& gl, std::uint64_t maxChunkBytes);
  ~NodeBuffer();
  NodeBuffer(const NodeBuffer&) = delete;
  NodeBuffer& operator=(const NodeBuffer&) = delete;

  // The most nodes the bindings can address, whatever the memory budget.
  [[nodiscard]] std::uint64_t addressableNodes() const { return nodesPerChunk_ * kMaxChunks; }
  [[nodiscard]] std::uint64_t nodesPerChunk() const { return nodesPerChunk_; }
  [[nodiscard]] std::uint64_t capacity() const { return capacity_; }
  [[nodiscard]] std::uint64_t bytes() const { return capacity_ * kNodeBytes; }
  [[nodiscard]] int chunkCount() const;

  // Reallocates to exactly `nodes` (at most addressableNodes()); contents are lost.
  void resize(std::uint64_t nodes);
  void resetCounter();
  void bind() const;  // storage at SSBO bindings 1..4, the counter at SSBO binding 0
  [[nodiscard]] std::uint64_t readCounter();

 private:
  QOpenGLFunctions_4_5_Core& gl_;
  std::uint64_t nodesPerChunk_;
  std::uint64_t capacity_ = 0;
  std::array<GLuint, kMaxChunks> chunks_{};
  GLuint unusedBindingBuffer_ = 0;  // bound to unused bindings
  GLuint counter_ = 0;
};

}  // namespace diaphane::render
