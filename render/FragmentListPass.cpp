#include "render/FragmentListPass.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "render/FrameTargets.h"
#include "render/GpuMemoryCheck.h"
#include "render/GpuScene.h"
#include "render/PassTimestamps.h"
#include "render/RenderFrame.h"
#include "render/ShaderBindings.h"
#include "util/Stopwatch.h"

namespace diaphane::render {
namespace {

constexpr GLuint kEndOfList = 0xFFFFFFFFU;
constexpr double kGrowth = 1.25;  // headroom when sizing the node buffer
constexpr int kFramesBeforeShrinking = 30;
// How far the opaque depth pre-pass is pushed back (glPolygonOffset: times the depth slope, and
// in units of the depth buffer's resolution at the triangle's depth).
constexpr float kPrePassOffsetFactor = 1.0F;
constexpr float kPrePassOffsetUnits = 4.0F;

std::uint64_t withHeadroom(std::uint64_t nodes) {
  return static_cast<std::uint64_t>(std::ceil(static_cast<double>(nodes) * kGrowth));
}

// The documented order in which segments are left out: the most transparent first, then the one
// with the most fragments, then the one drawn last in the case; so the same scene always loses
// the same segments, whatever the draw order.
std::vector<std::size_t> leaveOutOrder(const VisualState& state,
                                       const std::vector<std::size_t>& drawn,
                                       const std::vector<std::uint64_t>& counts) {
  std::vector<std::size_t> order(drawn.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    const float opacityA = state.segments[drawn[a]].opacity;
    const float opacityB = state.segments[drawn[b]].opacity;
    if (opacityA != opacityB) return opacityA < opacityB;
    if (counts[a] != counts[b]) return counts[a] > counts[b];
    return drawn[a] > drawn[b];
  });
  return order;
}

// The drawn segments that remain when whole ones are left out, in the documented order, until
// the counts of the rest fit the budget; the left-out ones go to `statistics`.
std::vector<std::size_t> leaveOutUntilFits(const VisualState& state,
                                           const std::vector<std::size_t>& drawn,
                                           const std::vector<std::uint64_t>& counts,
                                           std::uint64_t budget, FrameStatistics& statistics) {
  std::uint64_t total = std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
  std::vector<bool> omitted(drawn.size(), false);
  for (const std::size_t i : leaveOutOrder(state, drawn, counts)) {
    if (total <= budget) break;
    omitted[i] = true;
    total -= counts[i];
  }
  std::vector<std::size_t> kept;
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    if (omitted[i])
      statistics.omittedSegments.push_back(drawn[i]);
    else
      kept.push_back(drawn[i]);
  }
  std::sort(statistics.omittedSegments.begin(), statistics.omittedSegments.end());
  statistics.fallbackActive = true;
  return kept;
}

}  // namespace

FragmentListPass::FragmentListPass(QOpenGLFunctions_4_5_Core& gl, GpuMemoryCheck& memory)
    : gl_(gl),
      memory_(memory),
      depthProgram_(gl, "mesh.vert", "depth.frag"),
      fragmentsProgram_(gl, "mesh.vert", "fragments.frag") {}

void FragmentListPass::setChunkBytes(std::uint64_t chunkBytes) {
  nodes_ = std::make_unique<NodeBuffer>(gl_, chunkBytes);
  stage_ = Stage::Done;  // a build in progress has lost its buffer
}

void FragmentListPass::forgetCase() {
  refusedNodeLimit_.reset();
  previousFragments_ = 0;
  shrinkRun_ = 0;
  resize(0);  // the next frame sizes the buffer for the new case
  stage_ = Stage::Done;
}

std::uint64_t FragmentListPass::budgetNodes() const {
  const std::uint64_t budget =
      std::min(budgetBytes_ / NodeBuffer::kNodeBytes, nodes_->addressableNodes());
  return refusedNodeLimit_ ? std::min(budget, *refusedNodeLimit_) : budget;
}

// Every resize of the node buffer goes through here. When the GPU refuses the storage, half of
// it becomes the most this pass asks for, and the budget fallback leaves segments out to fit.
void FragmentListPass::resize(std::uint64_t nodes) {
  nodes_->resize(std::min(nodes, budgetNodes()));
  while (!memory_.succeeded(GpuResource::NodeBuffer, nodes_->bytes()) && nodes_->capacity() > 0) {
    refusedNodeLimit_ = nodes_->capacity() / 2;
    nodes_->resize(std::min(nodes, budgetNodes()));
  }
}

void FragmentListPass::begin(const RenderFrame& frame, std::vector<std::size_t> drawn) {
  drawn_ = std::move(drawn);
  opaque_.clear();
  if (frame.depthPrePass) {
    std::copy_if(
        drawn_.begin(), drawn_.end(), std::back_inserter(opaque_),
        [&](std::size_t segment) { return frame.state.segments[segment].opacity >= 1.0F; });
  }
  counts_.clear();
  const std::uint64_t pixels =
      static_cast<std::uint64_t>(frame.size.x) * static_cast<std::uint64_t>(frame.size.y);
  const std::uint64_t wanted =
      std::min(budgetNodes(), std::max(pixels, withHeadroom(previousFragments_)));
  // Grown at once; shrunk only after a run of frames that needed far less, so that a view going
  // back and forth between small interactive frames and full ones does not reallocate (a large
  // buffer costs its allocation on every change).
  shrinkRun_ = nodes_->capacity() > 4 * wanted ? shrinkRun_ + 1 : 0;
  if (nodes_->capacity() < wanted || shrinkRun_ > kFramesBeforeShrinking) {
    resize(wanted);
    shrinkRun_ = 0;
  }
  stage_ = Stage::StartAttempt;
}

bool FragmentListPass::advance(const PassContext& pass, double sliceMs,
                               FrameStatistics& statistics) {
  const Stopwatch slice;
  while (stage_ != Stage::Done) {
    runStage(pass, sliceMs - slice.elapsedMs(), statistics);
    if (stage_ != Stage::Done && slice.elapsedMs() >= sliceMs) return false;
  }
  return true;
}

double FragmentListPass::progress() const {
  if (stage_ == Stage::Done) return 1.0;
  if (stage_ == Stage::StartCount || stage_ == Stage::Count) {
    return drawn_.empty()
               ? 0.0
               : static_cast<double>(counts_.size()) / static_cast<double>(drawn_.size());
  }
  return attemptTriangles_ > 0
             ? static_cast<double>(attemptDrawn_) / static_cast<double>(attemptTriangles_)
             : 0.0;
}

void FragmentListPass::runStage(const PassContext& pass, double sliceMs,
                                FrameStatistics& statistics) {
  switch (stage_) {
    case Stage::StartAttempt: startAttempt(pass); break;
    case Stage::PrePass:
    case Stage::Append:
    case Stage::Count: drawPieces(pass, sliceMs); break;
    case Stage::CheckCounter: checkCounter(statistics); break;
    case Stage::StartCount:
      counted_ = {drawn_[counts_.size()]};
      clearForPass(pass);
      cursor_.restart();
      stage_ = Stage::Count;
      break;
    case Stage::Done: break;
  }
  if (stage_ == Stage::Count && cursor_.atEnd(counted_)) finishCount(pass, statistics);
}

const std::vector<std::size_t>& FragmentListPass::stageSegments() const {
  if (stage_ == Stage::PrePass) return opaque_;
  if (stage_ == Stage::Count) return counted_;
  return drawn_;
}

// Depth cleared for the pre-pass, heads to the end of list, the counter to 0.
void FragmentListPass::clearForPass(const PassContext& pass) {
  // Cleared as a colour attachment: llvmpipe orders such a clear with the draws that follow,
  // which it does not always do for glClearTexImage (later draws' lists are lost in some tiles).
  const GLuint endOfList[4] = {kEndOfList, kEndOfList, kEndOfList, kEndOfList};
  gl_.glClearNamedFramebufferuiv(pass.targets.headsFramebuffer(), GL_COLOR, 0, endOfList);
  const GLfloat farthest = 1.0F;
  gl_.glDepthMask(GL_TRUE);  // clears obey the mask
  gl_.glClearNamedFramebufferfv(pass.targets.depthFramebuffer(), GL_DEPTH, 0, &farthest);
  nodes_->resetCounter();
}

void FragmentListPass::startAttempt(const PassContext& pass) {
  clearForPass(pass);
  cursor_.restart();
  attemptTriangles_ =
      cursor_.left(pass.scene, pass.frame, opaque_) + cursor_.left(pass.scene, pass.frame, drawn_);
  attemptDrawn_ = 0;
  stage_ = opaque_.empty() ? Stage::Append : Stage::PrePass;
}

void FragmentListPass::setUpPrePass(const PassContext& pass) {
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, pass.targets.depthFramebuffer());
  gl_.glViewport(0, 0, pass.frame.size.x, pass.frame.size.y);
  gl_.glDisable(GL_CULL_FACE);  // two-sided: every crossing counts
  gl_.glDisable(GL_BLEND);
  gl_.glEnable(GL_DEPTH_TEST);
  gl_.glDepthMask(GL_TRUE);
  gl_.glDepthFunc(GL_LESS);
  // Window z cannot order surfaces closer than its resolution (with a 0.01 mm near plane, about
  // 0.5 mm at 300 mm and 6 mm at a metre), and the list pass must never reject a fragment in
  // front of an opaque surface; so the pre-pass depth is pushed back a few units. A fragment kept
  // just behind an opaque surface costs a node and no colour: the resolve sorts by t, and the
  // opaque one in front hides it exactly (alpha 255).
  gl_.glEnable(GL_POLYGON_OFFSET_FILL);
  gl_.glPolygonOffset(kPrePassOffsetFactor, kPrePassOffsetUnits);
  gl_.glBindVertexArray(pass.scene.vertexArray());
  pass.frame.applyTo(depthProgram_);
  depthProgram_.use();
}

void FragmentListPass::setUpAppend(const PassContext& pass) {
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, pass.targets.depthFramebuffer());
  gl_.glViewport(0, 0, pass.frame.size.x, pass.frame.size.y);
  gl_.glDisable(GL_CULL_FACE);
  gl_.glDisable(GL_BLEND);
  gl_.glEnable(GL_DEPTH_TEST);
  gl_.glDisable(GL_POLYGON_OFFSET_FILL);
  gl_.glDepthFunc(GL_LEQUAL);  // an opaque surface passes against its own pre-pass depth
  gl_.glDepthMask(GL_FALSE);
  gl_.glBindVertexArray(pass.scene.vertexArray());
  nodes_->bind();
  gl_.glBindImageTexture(ShaderBindings::kHeadsImage, pass.targets.heads(), 0, GL_FALSE, 0,
                         GL_READ_WRITE, GL_R32UI);
  pass.frame.applyTo(fragmentsProgram_);
  fragmentsProgram_.use();
  fragmentsProgram_.set("uCapacity", static_cast<unsigned>(std::min<std::uint64_t>(
                                         nodes_->capacity(), kEndOfList - 1)));
  fragmentsProgram_.set("uNodesPerChunk", static_cast<unsigned>(nodes_->nodesPerChunk()));
}

// Draws pieces of the stage's triangles until the slice is used or the stage is drawn. A piece
// is waited for (glFinish) when the slice is finite, so that its time is the piece's own and
// the next one can be sized from it.
void FragmentListPass::drawPieces(const PassContext& pass, double sliceMs) {
  const bool prePass = stage_ == Stage::PrePass;
  if (prePass)
    setUpPrePass(pass);
  else
    setUpAppend(pass);
  const PassTimestamps::Pass timed =
      prePass ? PassTimestamps::kDepthPass : PassTimestamps::kListPass;
  const std::vector<std::size_t>& segments = stageSegments();
  const bool bounded = std::isfinite(sliceMs);
  const auto setColor = [&](std::size_t segment) {
    if (prePass) return;
    const SegmentAppearance& look = pass.frame.state.segments[segment];
    fragmentsProgram_.set("uColor", glm::vec4(look.color, look.opacity));
  };
  const Stopwatch slice;
  do {
    const Stopwatch piece;
    const std::uint64_t wanted = triangles_.units(sliceMs - slice.elapsedMs(),
                                                  cursor_.left(pass.scene, pass.frame, segments));
    pass.timestamps.begin(timed);
    const std::uint64_t drawn = cursor_.draw(pass.scene, pass.frame, segments, wanted, setColor);
    pass.timestamps.end(timed);
    if (bounded) {
      gl_.glFinish();
      triangles_.record(drawn, piece.elapsedMs());
    }
    if (stage_ != Stage::Count) attemptDrawn_ += drawn;
  } while (!cursor_.atEnd(segments) && slice.elapsedMs() < sliceMs);
  if (!cursor_.atEnd(segments)) return;
  if (stage_ == Stage::PrePass) {
    stage_ = Stage::Append;
    cursor_.restart();
  } else if (stage_ == Stage::Append) {
    stage_ = Stage::CheckCounter;
  }
}

void FragmentListPass::checkCounter(FrameStatistics& statistics) {
  gl_.glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  ++statistics.attempts;
  const std::uint64_t needed = nodes_->readCounter();
  if (statistics.attempts == 1) statistics.fragmentsNeeded = needed;
  if (needed <= nodes_->capacity()) {
    statistics.fragments = needed;
    previousFragments_ = needed;
    statistics.nodeCapacity = nodes_->capacity();
    statistics.nodeBytes = nodes_->bytes();
    statistics.nodeChunks = nodes_->chunkCount();
    stage_ = Stage::Done;
    return;
  }
  // The budget may have dropped: the GPU can refuse a node buffer (resize).
  if (needed > budgetNodes()) {
    // Counting only (capacity 0), each segment alone and without the pre-pass: an upper bound
    // that holds whichever segments are later left out.
    capacityBeforeCount_ = nodes_->capacity();
    resize(0);
    counts_.clear();
    stage_ = drawn_.empty() ? Stage::StartAttempt : Stage::StartCount;
    return;
  }
  resize(std::min(budgetNodes(), withHeadroom(needed)));
  stage_ = Stage::StartAttempt;
}

void FragmentListPass::finishCount(const PassContext& pass, FrameStatistics& statistics) {
  counts_.push_back(nodes_->readCounter());
  if (counts_.size() < drawn_.size()) {
    stage_ = Stage::StartCount;
    return;
  }
  resize(capacityBeforeCount_);
  const std::uint64_t budget = budgetNodes();
  drawn_ = leaveOutUntilFits(pass.frame.state, drawn_, counts_, budget, statistics);
  std::erase_if(opaque_, [&](std::size_t segment) {
    return std::find(drawn_.begin(), drawn_.end(), segment) == drawn_.end();
  });
  resize(budget);
  // The kept segments fit by construction, unless the GPU refused the budget.
  stage_ = Stage::StartAttempt;
}

}  // namespace diaphane::render
