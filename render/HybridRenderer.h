#pragma once
// The hybrid renderer: exact per-pixel linked-list OIT for the meshes, composited with direct
// volume rendering of the image in one resolve pass (the corrected algorithm of docs/design.md; the
// rules both it and the CPU reference follow are in docs/rendering.md).
//
// Protocol of a frame, `render(state, view, projection, framebuffer, size)` or the same in pieces
// (beginFrame, advanceFrame), one class per step:
//  0. FrameCache: inputs equal to the last frame's show its kept result, and nothing runs;
//  1. FrameTargets: the per-pixel images, kept while the size stays;
//  2. ClassificationTable: the HU table, built again only when the classification changed;
//  3. FragmentListPass: opaque depth pre-pass, then every fragment of every drawn segment in
//     front of it appended to its pixel's list; the node buffer grows and the same frame is
//     rendered again when the counter passed its capacity, and past the node budget whole
//     segments are left out in a documented order (statistics().fallbackActive says so).
//     ListCache keeps the lists when nothing they depend on changed; OpaqueSurfacePass replaces
//     the lists when every drawn segment is opaque (its image kept the same way);
//  4. ResolvePass: one compute pass sorts each list and marches the volume, compositing each
//     fragment exactly at its depth; the depth-complexity mode colours the counts instead.
// Passes a scene does not need are skipped (no lists without drawn meshes, no march without a
// volume). The GL state a frame changes is put back when it ends (GlStateScope), so another
// renderer or Qt's painting in the same context is not disturbed. It needs a current OpenGL 4.5
// core context for its whole life.
#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "model/Case.h"
#include "render/FrameStatistics.h"
#include "render/GlLimits.h"
#include "render/GpuAllocationFailure.h"
#include "render/RendererSettings.h"
#include "render/VolumeResampling.h"
#include "render/VolumeTextureLimits.h"

namespace diaphane::render {

class ClassificationTable;
class FragmentListPass;
class FrameCache;
class FrameTargets;
class GpuMemoryCheck;
class GpuScene;
class ListCache;
class OpaqueSurfacePass;
class PassTimestamps;
struct PendingFrame;
class ResolvePass;
struct RenderFrame;

class HybridRenderer {
 public:
  // Throws std::runtime_error when the context lacks what the renderer needs.
  HybridRenderer();
  ~HybridRenderer();
  HybridRenderer(const HybridRenderer&) = delete;
  HybridRenderer& operator=(const HybridRenderer&) = delete;

  // Uploads the volume and the meshes; false (see sceneError) when the volume cannot be shown.
  // The renderer keeps a pointer, to upload again when the volume limits of the settings change:
  // the case must outlive the renderer or be replaced first.
  bool setCase(const Case& shownCase);
  void setSettings(const RendererSettings& settings);
  [[nodiscard]] const RendererSettings& settings() const { return settings_; }

  // One whole frame into `framebuffer` (of `size`): beginFrame, then advanceFrame to the end.
  void render(const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
              GLuint framebuffer, glm::ivec2 size);
  // The same frame in pieces, so that it can be spread over turns of the event loop:
  // beginFrame starts it (a frame still in progress is dropped), and each advanceFrame runs it
  // on for about `sliceMs` of work, at least one piece (a batch of triangles, a band of rows),
  // and says whether it is complete: shown in `framebuffer`, its statistics final. The pieces
  // give the image render() gives, bit for bit. `framebuffer` must stay until then; a new case
  // or settings drop the frame in progress.
  void beginFrame(const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
                  GLuint framebuffer, glm::ivec2 size);
  bool advanceFrame(double sliceMs);
  [[nodiscard]] bool frameInProgress() const { return pending_ != nullptr; }
  // How far the frame in progress has got, from 0 to 1.
  [[nodiscard]] double frameProgress() const;
  void abandonFrame();

  // Of the last completed frame.
  [[nodiscard]] const FrameStatistics& statistics() const { return completed_; }
  [[nodiscard]] const std::string& sceneError() const;
  // Set while the volume is shown resampled to fit the GPU's limits (RendererSettings).
  [[nodiscard]] const std::optional<VolumeResampling>& volumeResampling() const;
  // The latest allocation the GPU refused since the case was set (see FrameStatistics).
  [[nodiscard]] const std::optional<GpuAllocationFailure>& gpuMemoryFailure() const;
  // Whether the context reports a reset (glGetGraphicsResetStatus): every GL object of this
  // renderer is then gone, and its owner must build a new renderer in a working context.
  [[nodiscard]] bool contextWasReset();
  [[nodiscard]] const GlLimits& limits() const { return limits_; }
  // The ray step in millimetres the next frame will use.
  [[nodiscard]] double stepMm() const;
  // The step of RendererSettings::stepMm 0: half the smallest voxel spacing of the case shown.
  [[nodiscard]] double automaticStepMm() const;

 private:
  // Starts the frame; false when it is already complete (a kept frame, or no frame targets).
  bool startFrame(const VisualState& state, const glm::dmat4& view, const glm::dmat4& projection,
                  GLuint framebuffer, glm::ivec2 size);
  void presentKeptFrame(const VisualState& state, GLuint framebuffer, glm::ivec2 size);
  void skipFrame(const VisualState& state, GLuint framebuffer);
  void startMeshPass();
  void chooseMeshLevels();
  void startResolve();
  void runStage(double sliceMs);
  void advanceStage(double sliceMs);
  void finishFrame();
  [[nodiscard]] std::vector<std::size_t> drawnSegments(const VisualState& state) const;
  [[nodiscard]] bool drawsOpaqueSurfacesOnly(const RenderFrame& frame,
                                             const std::vector<std::size_t>& drawn) const;
  [[nodiscard]] VolumeTextureLimits volumeLimits() const;
  [[nodiscard]] std::uint64_t nodeChunkBytes() const;
  // The GL state every piece of a frame starts from, beyond what each pass sets itself.
  void prepareContext();
  void discardEarlierErrors();
  void collectErrors();
  void collectPassStatistics(glm::ivec2 size);
  // The frame's errors and the scene's state into the statistics: every frame ends here.
  void endFrame();

  QOpenGLFunctions_4_5_Core* gl_ = nullptr;
  GlLimits limits_;
  const Case* case_ = nullptr;
  RendererSettings settings_;
  FrameStatistics statistics_;  // of the frame in progress
  FrameStatistics completed_;
  unsigned frameErrors_ = 0;
  std::unique_ptr<GpuMemoryCheck> memory_;
  std::unique_ptr<GpuScene> scene_;
  std::unique_ptr<FrameTargets> targets_;
  std::unique_ptr<ClassificationTable> classification_;
  std::unique_ptr<FragmentListPass> lists_;
  std::unique_ptr<OpaqueSurfacePass> surfaces_;
  std::unique_ptr<ResolvePass> resolve_;
  std::unique_ptr<PassTimestamps> timestamps_;
  std::unique_ptr<FrameCache> frameCache_;
  std::unique_ptr<ListCache> listCache_;
  std::unique_ptr<ListCache> surfaceCache_;  // the same for OpaqueSurfacePass's image
  std::unique_ptr<PendingFrame> pending_;
};

}  // namespace diaphane::render
