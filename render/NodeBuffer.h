#pragma once
// The node storage of the fragment lists (12 bytes a node) and the counter (one SSBO word,
// incremented with atomicAdd; llvmpipe's atomic_uint counters are 4x slower) that hands out
// nodes. One SSBO binding may hold at most GL_MAX_SHADER_STORAGE_BLOCK_SIZE bytes, so the
// storage is split over up to kMaxChunks buffers (from ShaderBindings::kFirstNodeChunkBuffer on;
// see shaders/snippets/nodes.glsl).
// The counter keeps counting past the capacity: after a pass, `readCounter()` is the exact number
// of nodes the frame needed.
#include <QOpenGLFunctions_4_5_Core>
#include <array>
#include <cstdint>

#include "render/GlObject.h"
#include "render/ShaderBindings.h"

namespace diaphane::render {

class NodeBuffer {
 public:
  static constexpr int kMaxChunks = static_cast<int>(ShaderBindings::kNodeChunkBuffers);
  static constexpr std::uint64_t kNodeBytes = 12;

  NodeBuffer(QOpenGLFunctions_4_5_Core& gl, std::uint64_t maxChunkBytes);

  // The most nodes the bindings can address, whatever the memory budget.
  [[nodiscard]] std::uint64_t addressableNodes() const { return nodesPerChunk_ * kMaxChunks; }
  [[nodiscard]] std::uint64_t nodesPerChunk() const { return nodesPerChunk_; }
  [[nodiscard]] std::uint64_t capacity() const { return capacity_; }
  [[nodiscard]] std::uint64_t bytes() const { return capacity_ * kNodeBytes; }
  [[nodiscard]] int chunkCount() const;

  // Reallocates to exactly `nodes` (at most addressableNodes()); contents are lost.
  void resize(std::uint64_t nodes);
  void resetCounter();
  void bind() const;  // the chunks and the counter at their ShaderBindings
  [[nodiscard]] std::uint64_t readCounter();

 private:
  QOpenGLFunctions_4_5_Core& gl_;
  std::uint64_t nodesPerChunk_;
  std::uint64_t capacity_ = 0;
  std::array<GlBuffer, kMaxChunks> chunks_;
  GlBuffer unusedBindingBuffer_;  // bound to unused bindings
  GlBuffer counter_;
};

}  // namespace diaphane::render
