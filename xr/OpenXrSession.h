#pragma once
// An OpenXR session on the GL context current on this thread (XR_KHR_opengl_enable, GLX):
// instance, head-mounted system, session, the LOCAL and VIEW reference spaces, and one
// swapchain per eye at the runtime's recommended size.
// - The controllers are read each frame (XrControllerInput) into HeadsetFrame::hands.
// - frame() handles the runtime's events (the session begins when the runtime says it is ready,
//   and ends when it stops) and, while it runs, waits for the runtime's frame, locates the head
//   and eyes, has each eye rendered into the session's own frame by the caller (the same hybrid
//   renderer as the desktop, with the eye's view and projection), copies it into the eye's
//   swapchain image and submits one projection layer.
// - The eyes' frames stay readable after the frame (eyeFrame), for the desktop mirror.
// - The GL context must be current for every call, the destructor included.
// Everything that fails throws XrFailure naming the OpenXR call and its result; a frame that
// fails after xrBeginFrame is ended (with no layer) before the failure is thrown on.
#include <openxr/openxr.h>
#include <QOpenGLFunctions_4_5_Core>
#include <array>
#include <functional>
#include <memory>
#include <string>

#include "xr/HeadsetFrame.h"

namespace diaphane::render {
class OffscreenFramebuffer;
}

namespace diaphane::xr {

class XrControllerInput;
class XrEyeSwapchain;

class OpenXrSession {
 public:
  using EyeRenderer =
      std::function<void(const HeadsetFrame& frame, int eye, GLuint framebuffer, glm::ivec2 size)>;

  explicit OpenXrSession(QOpenGLFunctions_4_5_Core& gl);
  ~OpenXrSession();
  OpenXrSession(const OpenXrSession&) = delete;
  OpenXrSession& operator=(const OpenXrSession&) = delete;

  // True when a frame was rendered and submitted.
  bool frame(const EyeRenderer& render);
  // Asks the runtime to end the session; ended() follows through the runtime's events.
  void requestEnd();
  [[nodiscard]] bool ended() const { return ended_; }
  [[nodiscard]] bool running() const { return running_; }
  // The runtime's name and version ("Monado 21.0.0").
  [[nodiscard]] const std::string& runtimeName() const { return runtimeName_; }
  // The last frame rendered for `eye` (0 left, 1 right); null before the first.
  [[nodiscard]] render::OffscreenFramebuffer* eyeFrame(int eye) const;
  [[nodiscard]] const HeadsetFrame& lastFrame() const { return lastFrame_; }
  // The runtime's display period at the last xrWaitFrame (11.1 ms at 90 Hz); 0 before.
  [[nodiscard]] double displayPeriodMs() const { return displayPeriodMs_; }

 private:
  void createInstance();
  void createSystem();
  void chooseBlendMode();
  void createSession();
  void createSwapchains();
  void pollEvents();
  void onStateChanged(XrSessionState state);
  bool locate(XrTime time, HeadsetFrame& located);
  bool renderAndEnd(const XrFrameState& state, const EyeRenderer& render);
  void destroy();

  QOpenGLFunctions_4_5_Core& gl_;
  XrInstance instance_ = XR_NULL_HANDLE;
  XrSystemId system_ = XR_NULL_SYSTEM_ID;
  XrSession session_ = XR_NULL_HANDLE;
  XrSpace local_ = XR_NULL_HANDLE;
  XrSpace head_ = XR_NULL_HANDLE;
  std::array<glm::ivec2, 2> eyeSizes_{};
  std::array<std::unique_ptr<XrEyeSwapchain>, 2> swapchains_;
  std::unique_ptr<XrControllerInput> controllers_;
  std::array<std::unique_ptr<render::OffscreenFramebuffer>, 2> eyeFrames_;
  std::array<bool, 2> eyeRendered_{false, false};
  HeadsetFrame lastFrame_;
  std::string runtimeName_;
  double displayPeriodMs_ = 0.0;
  XrEnvironmentBlendMode blendMode_ = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  bool running_ = false;
  bool ended_ = false;
};

}  // namespace diaphane::xr
