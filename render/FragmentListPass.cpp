#include "render/FragmentListPass.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "render/FrameTargets.h"
#include "render/GpuMemoryCheck.h"
#include "render/GpuScene.h"
#include "render/PassTimestamps.h"
#include "render/RenderFrame.h"
#include "render/ShaderBindings.h"

namespace diaphane::render {
namespace {

constexpr GLuint kEndOfList = 0xFFFFFFFFU;
constexpr double kGrowth = 1.25;  // headroom when sizing the node buffer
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

}  // namespace

FragmentListPass::FragmentListPass(QOpenGLFunctions_4_5_Core& gl, GpuMemoryCheck& memory)
    : gl_(gl),
      memory_(memory),
      depthProgram_(gl, "mesh.vert", "depth.frag"),
      fragmentsProgram_(gl, "mesh.vert", "fragments.frag") {}

void FragmentListPass::setChunkBytes(std::uint64_t chunkBytes) {
  nodes_ = std::make_unique<NodeBuffer>(gl_, chunkBytes);
}

void FragmentListPass::forgetCase() {
  refusedNodeLimit_.reset();
  previousFragments_ = 0;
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

void FragmentListPass::build(const RenderFrame& frame, std::vector<std::size_t> drawn,
                             const GpuScene& scene, const FrameTargets& targets,
                             PassTimestamps& timestamps, FrameStatistics& statistics) {
  const PassContext pass{frame, scene, targets, timestamps};
  const std::uint64_t pixels =
      static_cast<std::uint64_t>(frame.size.x) * static_cast<std::uint64_t>(frame.size.y);
  const std::uint64_t wanted =
      std::min(budgetNodes(), std::max(pixels, withHeadroom(previousFragments_)));
  if (nodes_->capacity() < wanted || nodes_->capacity() > 4 * wanted) resize(wanted);
  for (;;) {
    runPass(pass, drawn, frame.depthPrePass);
    ++statistics.attempts;
    const std::uint64_t needed = nodes_->readCounter();
    if (statistics.attempts == 1) statistics.fragmentsNeeded = needed;
    if (needed <= nodes_->capacity()) {
      statistics.fragments = needed;
      previousFragments_ = needed;
      break;
    }
    // The budget may have dropped: the GPU can refuse a node buffer (resize).
    const std::uint64_t budget = budgetNodes();
    if (needed > budget) {
      drawn = leaveOutUntilFits(pass, drawn, budget, statistics);
      resize(budget);
      continue;  // the kept segments fit by construction, unless the GPU refused the budget
    }
    resize(std::min(budget, withHeadroom(needed)));
  }
  statistics.nodeCapacity = nodes_->capacity();
  statistics.nodeBytes = nodes_->bytes();
  statistics.nodeChunks = nodes_->chunkCount();
}

void FragmentListPass::runPass(const PassContext& pass, const std::vector<std::size_t>& drawn,
                               bool depthPrePass) {
  gl_.glBindFramebuffer(GL_FRAMEBUFFER, pass.targets.depthFramebuffer());
  gl_.glViewport(0, 0, pass.frame.size.x, pass.frame.size.y);
  gl_.glDisable(GL_CULL_FACE);  // two-sided: every crossing counts
  gl_.glDisable(GL_BLEND);
  gl_.glEnable(GL_DEPTH_TEST);
  gl_.glDepthMask(GL_TRUE);
  gl_.glClearDepth(1.0);
  gl_.glClear(GL_DEPTH_BUFFER_BIT);
  gl_.glBindVertexArray(pass.scene.vertexArray());
  pass.timestamps.mark(PassTimestamps::kDepthPassStart);
  if (depthPrePass) drawDepthPrePass(pass, drawn);
  pass.timestamps.mark(PassTimestamps::kListPassStart);
  appendFragments(pass, drawn);
  pass.timestamps.mark(PassTimestamps::kListPassEnd);
  gl_.glMemoryBarrier(GL_SHADER_IMAGE_ACCESS_BARRIER_BIT | GL_SHADER_STORAGE_BARRIER_BIT);
  gl_.glDepthMask(GL_TRUE);
  gl_.glDisable(GL_DEPTH_TEST);
}

void FragmentListPass::drawDepthPrePass(const PassContext& pass,
                                        const std::vector<std::size_t>& drawn) {
  pass.frame.applyTo(depthProgram_);
  depthProgram_.use();
  gl_.glDepthFunc(GL_LESS);
  // Window z cannot order surfaces closer than its resolution (with a 0.01 mm near plane, about
  // 0.5 mm at 300 mm and 6 mm at a metre), and the list pass must never reject a fragment in
  // front of an opaque surface; so the pre-pass depth is pushed back a few units. A fragment kept
  // just behind an opaque surface costs a node and no colour: the resolve sorts by t, and the
  // opaque one in front hides it exactly (alpha 255).
  gl_.glEnable(GL_POLYGON_OFFSET_FILL);
  gl_.glPolygonOffset(kPrePassOffsetFactor, kPrePassOffsetUnits);
  for (const std::size_t segment : drawn) {
    if (pass.frame.state.segments[segment].opacity >= 1.0F) pass.scene.draw(segment);
  }
  gl_.glDisable(GL_POLYGON_OFFSET_FILL);
}

void FragmentListPass::appendFragments(const PassContext& pass,
                                       const std::vector<std::size_t>& drawn) {
  // Cleared as a colour attachment: llvmpipe orders such a clear with the draws that follow,
  // which it does not always do for glClearTexImage (later draws' lists are lost in some tiles).
  const GLuint endOfList[4] = {kEndOfList, kEndOfList, kEndOfList, kEndOfList};
  gl_.glClearNamedFramebufferuiv(pass.targets.headsFramebuffer(), GL_COLOR, 0, endOfList);
  nodes_->resetCounter();
  nodes_->bind();
  gl_.glBindImageTexture(ShaderBindings::kHeadsImage, pass.targets.heads(), 0, GL_FALSE, 0,
                         GL_READ_WRITE, GL_R32UI);
  pass.frame.applyTo(fragmentsProgram_);
  fragmentsProgram_.use();
  fragmentsProgram_.set("uCapacity", static_cast<unsigned>(std::min<std::uint64_t>(
                                         nodes_->capacity(), kEndOfList - 1)));
  fragmentsProgram_.set("uNodesPerChunk", static_cast<unsigned>(nodes_->nodesPerChunk()));
  gl_.glDepthFunc(GL_LEQUAL);  // an opaque surface passes against its own pre-pass depth
  gl_.glDepthMask(GL_FALSE);
  for (const std::size_t segment : drawn) {
    const SegmentAppearance& look = pass.frame.state.segments[segment];
    fragmentsProgram_.set("uColor", glm::vec4(look.color, look.opacity));
    pass.scene.draw(segment);
  }
}

std::vector<std::uint64_t> FragmentListPass::countPerSegment(
    const PassContext& pass, const std::vector<std::size_t>& drawn) {
  // Counting only (capacity 0), without the pre-pass: an upper bound that holds whichever
  // segments are later left out.
  const std::uint64_t capacity = nodes_->capacity();
  resize(0);
  std::vector<std::uint64_t> counts;
  for (const std::size_t segment : drawn) {
    runPass(pass, {segment}, false);  // the counter restarts at 0 for each pass
    counts.push_back(nodes_->readCounter());
  }
  resize(capacity);
  return counts;
}

std::vector<std::size_t> FragmentListPass::leaveOutUntilFits(const PassContext& pass,
                                                             const std::vector<std::size_t>& drawn,
                                                             std::uint64_t budget,
                                                             FrameStatistics& statistics) {
  const std::vector<std::uint64_t> counts = countPerSegment(pass, drawn);
  std::uint64_t total = std::accumulate(counts.begin(), counts.end(), std::uint64_t{0});
  std::vector<bool> omitted(drawn.size(), false);
  for (const std::size_t i : leaveOutOrder(pass.frame.state, drawn, counts)) {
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

}  // namespace diaphane::render
