#pragma once
// Pass 1 of a frame: every fragment of the drawn segments appended to its pixel's linked list.
//  1. an opaque depth pre-pass (segments at opacity 1) so that fragments behind them are
//     rejected early;
//  2. the list pass, into the node buffer, with the counter counting past its capacity;
//  3. the counter read back: when it passed the capacity the buffer grows to fit and the same
//     frame is rendered again; past the node budget (or after the GPU refused a buffer) whole
//     segments are left out in a documented order (docs/rendering.md) and the statistics say so.
// The buffer is sized from the previous frame, with headroom, so that a steady view needs one
// attempt. The triangles are drawn in pieces (`advance`), each within a slice of time, so that a
// frame can be built across turns of the event loop; the lists are the same however it is cut.
#include <QOpenGLFunctions_4_5_Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "model/PieceSizer.h"
#include "render/FrameStatistics.h"
#include "render/NodeBuffer.h"
#include "render/PassContext.h"
#include "render/ShaderProgram.h"
#include "render/TriangleCursor.h"

namespace diaphane::render {

class GpuMemoryCheck;

class FragmentListPass {
 public:
  FragmentListPass(QOpenGLFunctions_4_5_Core& gl, GpuMemoryCheck& memory);

  // A new node buffer of chunks of `chunkBytes` (at most one SSBO binding); its lists are lost.
  void setChunkBytes(std::uint64_t chunkBytes);
  void setBudgetBytes(std::uint64_t budgetBytes) { budgetBytes_ = budgetBytes; }
  // A new case may fit where the last one did not, and sizes nothing like it.
  void forgetCase();

  // Starts building the lists of `drawn` for `frame`: sizes the node buffer.
  void begin(const RenderFrame& frame, std::vector<std::size_t> drawn);
  // Builds on for about `sliceMs` (infinite: to the end), at least one piece of triangles. True
  // once the lists are complete in the node buffer and the frame targets' heads, with their
  // figures in `statistics` (attempts, fragments, node buffer, fallback).
  bool advance(const PassContext& pass, double sliceMs, FrameStatistics& statistics);
  // How far the current build has got, 0 to 1 (by triangles, within its attempt).
  [[nodiscard]] double progress() const;
  [[nodiscard]] const NodeBuffer& nodes() const { return *nodes_; }

 private:
  enum class Stage { StartAttempt, PrePass, Append, CheckCounter, StartCount, Count, Done };

  void runStage(const PassContext& pass, double sliceMs, FrameStatistics& statistics);
  void startAttempt(const PassContext& pass);
  void drawPieces(const PassContext& pass, double sliceMs);
  void setUpPrePass(const PassContext& pass);
  void setUpAppend(const PassContext& pass);
  void clearForPass(const PassContext& pass);
  void checkCounter(FrameStatistics& statistics);
  void finishCount(const PassContext& pass, FrameStatistics& statistics);
  [[nodiscard]] const std::vector<std::size_t>& stageSegments() const;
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
  int shrinkRun_ = 0;  // frames in a row that needed less than a quarter of the buffer
  PieceSizer triangles_{4096};

  // The build in progress.
  Stage stage_ = Stage::Done;
  std::vector<std::size_t> drawn_;   // left out ones removed by the budget fallback
  std::vector<std::size_t> opaque_;  // the drawn segments the depth pre-pass draws
  TriangleCursor cursor_;
  std::uint64_t attemptTriangles_ = 0;  // the pre-pass's and the list pass's, for progress()
  std::uint64_t attemptDrawn_ = 0;
  // The budget fallback counts each drawn segment's fragments alone (capacity 0, no pre-pass).
  std::vector<std::size_t> counted_;  // the one segment being counted
  std::vector<std::uint64_t> counts_;
  std::uint64_t capacityBeforeCount_ = 0;
};

}  // namespace diaphane::render
