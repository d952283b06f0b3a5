#pragma once
// Pass 1 of a frame: every fragment of the drawn segments appended to its pixel's linked list.
//  1. an opaque depth pre-pass (segments at opacity 1) so that fragments behind them are
//     rejected early;
//  2. the list pass, into the node buffer, with the counter counting past its capacity;
//  3. the counter read back: when it passed the capacity the buffer grows to fit and the same
//     frame is rendered again; past the node budget (or after the GPU refused a buffer) whole
//     segments are left out in a documented order (docs/rendering.md) and the statistics say so.
// The buffer is sized from the previous frame, with headroom, so that a steady view needs one
// attempt.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "render/FrameStatistics.h"
#include "render/NodeBuffer.h"
#include "render/ShaderProgram.h"

namespace diaphane::render {

class FrameTargets;
class GpuMemoryCheck;
class GpuScene;
class PassTimestamps;
struct RenderFrame;

class FragmentListPass {
 public:
  FragmentListPass(QOpenGLFunctions_4_5_Core& gl, GpuMemoryCheck& memory);

  // A new node buffer of chunks of `chunkBytes` (at most one SSBO binding); its lists are lost.
  void setChunkBytes(std::uint64_t chunkBytes);
  void setBudgetBytes(std::uint64_t budgetBytes) { budgetBytes_ = budgetBytes; }
  // A new case may fit where the last one did not, and sizes nothing like it.
  void forgetCase();

  // Builds the lists of `drawn` into the node buffer and the frame targets' heads; fills the
  // list figures of `statistics` (attempts, fragments, node buffer, fallback).
  void build(const RenderFrame& frame, std::vector<std::size_t> drawn, const GpuScene& scene,
             const FrameTargets& targets, PassTimestamps& timestamps, FrameStatistics& statistics);
  [[nodiscard]] const NodeBuffer& nodes() const { return *nodes_; }

 private:
  struct PassContext {
    const RenderFrame& frame;
    const GpuScene& scene;
    const FrameTargets& targets;
    PassTimestamps& timestamps;
  };

  void runPass(const PassContext& pass, const std::vector<std::size_t>& drawn, bool depthPrePass);
  void drawDepthPrePass(const PassContext& pass, const std::vector<std::size_t>& drawn);
  void appendFragments(const PassContext& pass, const std::vector<std::size_t>& drawn);
  [[nodiscard]] std::vector<std::uint64_t> countPerSegment(const PassContext& pass,
                                                           const std::vector<std::size_t>& drawn);
  [[nodiscard]] std::vector<std::size_t> leaveOutUntilFits(const PassContext& pass,
                                                           const std::vector<std::size_t>& drawn,
                                                           std::uint64_t budget,
                                                           FrameStatistics& statistics);
  void resize(std::uint64_t nodes);
  [[nodiscard]] std::uint64_t budgetNodes() const;

  QOpenGLFunctions_4_5_Core& gl_;
  GpuMemoryCheck& memory_;
  ShaderProgram depthProgram_;
  ShaderProgram fragmentsProgram_;
  std::unique_ptr<NodeBuffer> nodes_;
  std::uint64_t budgetBytes_ = 0;
  // After the GPU refused a node buffer, the most nodes asked for until the next case.
  std::optional<std::uint64_t> refusedNodeLimit_;
  std::uint64_t previousFragments_ = 0;
};

}  // namespace diaphane::render
