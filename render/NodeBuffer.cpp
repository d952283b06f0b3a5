#include "render/NodeBuffer.h"

#include <algorithm>

namespace diaphane::render {

namespace {
// Qt's glNamedBufferData takes a GLsizei, so one buffer stays below 2 GiB whatever the GPU allows.
constexpr std::uint64_t kLargestBuffer = 0x7FFFFFF0ULL;
}  // namespace

NodeBuffer::NodeBuffer(QOpenGLFunctions_4_5_Core& gl, std::uint64_t maxChunkBytes)
    : gl_(gl),
      nodesPerChunk_(
          std::max<std::uint64_t>(std::min(maxChunkBytes, kLargestBuffer) / kNodeBytes, 1)) {
  for (GlBuffer& chunk : chunks_) chunk = GlBuffer::create(gl_);
  unusedBindingBuffer_ = GlBuffer::create(gl_);
  gl_.glNamedBufferData(unusedBindingBuffer_.id(), static_cast<GLsizei>(kNodeBytes), nullptr,
                        GL_DYNAMIC_COPY);
  counter_ = GlBuffer::create(gl_);
  gl_.glNamedBufferData(counter_.id(), sizeof(GLuint), nullptr, GL_DYNAMIC_COPY);
}

int NodeBuffer::chunkCount() const {
  return static_cast<int>((capacity_ + nodesPerChunk_ - 1) / nodesPerChunk_);
}

void NodeBuffer::resize(std::uint64_t nodes) {
  capacity_ = std::min(nodes, addressableNodes());
  for (int chunk = 0; chunk < kMaxChunks; ++chunk) {
    const std::uint64_t first = static_cast<std::uint64_t>(chunk) * nodesPerChunk_;
    const std::uint64_t count = capacity_ > first ? std::min(nodesPerChunk_, capacity_ - first) : 0;
    // An empty chunk keeps a minimal store so that no binding is ever left without a buffer.
    const auto bytes = static_cast<GLsizei>(std::max<std::uint64_t>(count, 1) * kNodeBytes);
    gl_.glNamedBufferData(chunks_[static_cast<std::size_t>(chunk)].id(), bytes, nullptr,
                          GL_DYNAMIC_COPY);
  }
}

void NodeBuffer::resetCounter() {
  const GLuint zero = 0;
  gl_.glNamedBufferSubData(counter_.id(), 0, sizeof zero, &zero);
}

void NodeBuffer::bind() const {
  for (int chunk = 0; chunk < kMaxChunks; ++chunk) {
    const bool used = chunk < chunkCount();
    const GlBuffer& buffer = used ? chunks_[static_cast<std::size_t>(chunk)] : unusedBindingBuffer_;
    gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER,
                         ShaderBindings::kFirstNodeChunkBuffer + static_cast<GLuint>(chunk),
                         buffer.id());
  }
  gl_.glBindBufferBase(GL_SHADER_STORAGE_BUFFER, ShaderBindings::kNodeCounterBuffer, counter_.id());
}

std::uint64_t NodeBuffer::readCounter() {
  gl_.glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_BUFFER_UPDATE_BARRIER_BIT);
  GLuint value = 0;
  gl_.glGetNamedBufferSubData(counter_.id(), 0, sizeof value, &value);
  return value;
}

}  // namespace diaphane::render
