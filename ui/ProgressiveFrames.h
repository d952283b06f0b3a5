#pragma once
// The 3D view's frames, never one that holds the window: each is rendered in pieces of a few
// milliseconds between turns of the event loop (HybridRenderer::beginFrame / advanceFrame, or
// the stereo pair's), so input is handled while it draws. When what the view shows changes (a
// drag, a slider, the wheel, a resize), the next frame is rendered at the quality that keeps to
// the frame budget (ProgressiveQuality, from the cost of the frames before) and shown scaled up;
// when nothing changes any more, better frames follow up to full quality, which is exactly the
// frame one uninterrupted full render gives. A refinement in progress is dropped for a change;
// a frame at the interactive quality is finished first, since it is short.
#include <QOpenGLFunctions_4_5_Core>
#include <glm/glm.hpp>
#include <memory>
#include <optional>

#include "model/Camera.h"
#include "model/FrameQuality.h"
#include "model/Mesh.h"
#include "model/ProgressiveQuality.h"
#include "model/VisualState.h"
#include "render/FrameStatistics.h"
#include "render/RendererSettings.h"
#include "render/StereoMode.h"

namespace diaphane::render {
class HybridRenderer;
class OffscreenFramebuffer;
class StereoCompositor;
}  // namespace diaphane::render

namespace diaphane::ui {

class ProgressiveFrames {
 public:
  // The frames below full quality draw each mesh at the coarsest level within this many pixels
  // of the full surface (render::RendererSettings::meshDetailPixels).
  static constexpr double kCheaperMeshDetailPixels = 0.5;

  // Everything a frame of the view depends on.
  struct Inputs {
    VisualState state;
    Camera camera;
    Bounds scene;
    glm::ivec2 viewSize{1};
    render::RendererSettings settings;
    render::StereoMode stereo = render::StereoMode::Off;
    double interpupillaryMm = 0.0;
    bool operator==(const Inputs& other) const;
  };
  enum class Step {
    Idle,     // the frame shown is the full-quality frame of the inputs
    Working,  // a frame is in progress
    Shown,    // a new frame is ready to be presented
  };

  // The renderer stays the caller's, in the current context; frames are rendered with its
  // settings (the step scaled for a cheaper quality).
  ProgressiveFrames(QOpenGLFunctions_4_5_Core& gl, render::HybridRenderer& renderer);
  ~ProgressiveFrames();
  ProgressiveFrames(const ProgressiveFrames&) = delete;
  ProgressiveFrames& operator=(const ProgressiveFrames&) = delete;

  // Runs the frames on for about `sliceMs`; the context must be current.
  Step advance(const Inputs& inputs, double sliceMs);
  // Draws the frame shown into `framebuffer` of `size`, scaled when it is smaller.
  void present(GLuint framebuffer, glm::ivec2 size) const;
  // Drops the frame in progress (the renderer is wanted for something else).
  void drop();
  // Forgets the frame shown too: the next frame starts again from the cheapest quality.
  void reset();

  [[nodiscard]] bool hasFrame() const { return shown_ != nullptr; }
  [[nodiscard]] bool converged(const Inputs& inputs) const;
  [[nodiscard]] const render::FrameStatistics& statistics() const { return statistics_; }
  [[nodiscard]] FrameQuality shownQuality() const;
  [[nodiscard]] glm::ivec2 shownSize() const;
  // When the inputs of the frame shown were taken (steady clock, ms), for the input delay.
  [[nodiscard]] double shownInputsAtMs() const;
  // A refinement (a better frame of what is shown) is in progress.
  [[nodiscard]] bool refining() const { return inProgress_ && !inProgress_->interactive; }
  // How far the frame in progress has got, 0 to 1; 1 when none is.
  [[nodiscard]] double progress() const;
  [[nodiscard]] ProgressiveQuality& quality() { return quality_; }

 private:
  struct Order {
    Inputs inputs;
    FrameQuality quality;
    glm::ivec2 size{1};  // rendered at
    bool interactive = false;
    double inputsAtMs = 0.0;
    bool followsFrame = false;  // started as soon as the frame before it was shown
  };

  void start(const Inputs& inputs);
  void begin(Order order);
  [[nodiscard]] render::RendererSettings settingsFor(const Order& order) const;
  [[nodiscard]] bool meshPassLikely(const Inputs& inputs) const;
  [[nodiscard]] std::uint64_t lastListPixels() const;
  [[nodiscard]] std::optional<FrameQuality> currentInteractiveQuality() const;
  void finish();

  QOpenGLFunctions_4_5_Core& gl_;
  render::HybridRenderer& renderer_;
  std::unique_ptr<render::StereoCompositor> stereo_;
  std::unique_ptr<render::OffscreenFramebuffer> shown_;
  std::unique_ptr<render::OffscreenFramebuffer> drawing_;
  std::optional<Order> inProgress_;
  std::optional<Order> shownOrder_;
  double lastShownAtMs_ = 0.0;
  ProgressiveQuality quality_;
  render::FrameStatistics statistics_;
};

}  // namespace diaphane::ui
