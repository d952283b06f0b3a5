#include "xr/OpenXrSession.h"

#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr_platform.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "render/OffscreenFramebuffer.h"
#include "xr/GlxGraphicsBinding.h"
#include "xr/OpenXrRuntimeProbe.h"
#include "xr/XrControllerInput.h"
#include "xr/XrEyeSwapchain.h"
#include "xr/XrFailure.h"
#include "xr/XrPoseConversion.h"

#include "xr/XrStruct.h"

namespace diaphane::xr {
namespace {

constexpr XrViewConfigurationType kStereo = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
// Formats in order of preference. sRGB first: the renderer writes display-ready 8-bit values,
// which an sRGB image holds as they are (a linear one would be brightened by the compositor).
constexpr std::array<std::int64_t, 2> kFormats{0x8C43 /* GL_SRGB8_ALPHA8 */, 0x8058 /* GL_RGBA8 */};

XrReferenceSpaceCreateInfo referenceSpace(XrReferenceSpaceType type) {
  auto info = xrStruct<XrReferenceSpaceCreateInfo>(XR_TYPE_REFERENCE_SPACE_CREATE_INFO);
  info.referenceSpaceType = type;
  info.poseInReferenceSpace.orientation.w = 1.0F;
  return info;
}

}  // namespace

OpenXrSession::OpenXrSession(QOpenGLFunctions_4_5_Core& gl) : gl_(gl) {
  try {
    createInstance();
    createSystem();
    createSession();
    createSwapchains();
    controllers_ = std::make_unique<XrControllerInput>(instance_, session_);
  } catch (...) {
    destroy();
    throw;
  }
}

OpenXrSession::~OpenXrSession() { destroy(); }

void OpenXrSession::destroy() {
  controllers_.reset();
  for (auto& swapchain : swapchains_) swapchain.reset();
  for (auto& eyeFrame : eyeFrames_) eyeFrame.reset();
  if (head_ != XR_NULL_HANDLE) xrDestroySpace(head_);
  if (local_ != XR_NULL_HANDLE) xrDestroySpace(local_);
  if (session_ != XR_NULL_HANDLE) xrDestroySession(session_);
  if (instance_ != XR_NULL_HANDLE) xrDestroyInstance(instance_);
  head_ = local_ = XR_NULL_HANDLE;
  session_ = XR_NULL_HANDLE;
  instance_ = XR_NULL_HANDLE;
  running_ = false;
}

void OpenXrSession::createInstance() {
  OpenXrRuntimeProbe::quietLoaderUnlessVerbose();
  const char* extensions[] = {XR_KHR_OPENGL_ENABLE_EXTENSION_NAME};
  auto info = xrStruct<XrInstanceCreateInfo>(XR_TYPE_INSTANCE_CREATE_INFO);
  std::strncpy(info.applicationInfo.applicationName, "Diaphane", XR_MAX_APPLICATION_NAME_SIZE - 1);
  std::strncpy(info.applicationInfo.engineName, "Diaphane hybrid renderer",
               XR_MAX_ENGINE_NAME_SIZE - 1);
  // OpenXR 1.0, whatever the headers are: a 1.0 runtime refuses an instance asking for 1.1.
  info.applicationInfo.apiVersion = XR_MAKE_VERSION(1, 0, XR_VERSION_PATCH(XR_CURRENT_API_VERSION));
  info.enabledExtensionCount = 1;
  info.enabledExtensionNames = extensions;
  XrFailure::check(xrCreateInstance(&info, &instance_), "xrCreateInstance");
  auto properties = xrStruct<XrInstanceProperties>(XR_TYPE_INSTANCE_PROPERTIES);
  XrFailure::check(xrGetInstanceProperties(instance_, &properties), "xrGetInstanceProperties");
  runtimeName_ = std::string(properties.runtimeName) + " " +
                 std::to_string(XR_VERSION_MAJOR(properties.runtimeVersion)) + "." +
                 std::to_string(XR_VERSION_MINOR(properties.runtimeVersion)) + "." +
                 std::to_string(XR_VERSION_PATCH(properties.runtimeVersion));
}

void OpenXrSession::createSystem() {
  auto info = xrStruct<XrSystemGetInfo>(XR_TYPE_SYSTEM_GET_INFO);
  info.formFactor = XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY;
  const XrResult result = xrGetSystem(instance_, &info, &system_);
  if (result == XR_ERROR_FORM_FACTOR_UNAVAILABLE) {
    throw XrFailure("no headset is connected to " + runtimeName_ +
                    " (XR_ERROR_FORM_FACTOR_UNAVAILABLE)");
  }
  XrFailure::check(result, "xrGetSystem");
  std::uint32_t count = 0;
  XrFailure::check(
      xrEnumerateViewConfigurationViews(instance_, system_, kStereo, 0, &count, nullptr),
      "xrEnumerateViewConfigurationViews");
  if (count != 2)
    throw XrFailure("the headset's stereo view configuration has " + std::to_string(count) +
                    " views, not 2");
  std::vector<XrViewConfigurationView> views(
      count, xrStruct<XrViewConfigurationView>(XR_TYPE_VIEW_CONFIGURATION_VIEW));
  XrFailure::check(
      xrEnumerateViewConfigurationViews(instance_, system_, kStereo, count, &count, views.data()),
      "xrEnumerateViewConfigurationViews");
  chooseBlendMode();
  for (std::size_t eye = 0; eye < 2; ++eye) {
    eyeSizes_[eye] = {static_cast<int>(views[eye].recommendedImageRectWidth),
                      static_cast<int>(views[eye].recommendedImageRectHeight)};
    if (eyeSizes_[eye].x < 1 || eyeSizes_[eye].y < 1)
      throw XrFailure("the headset recommends an empty eye image");
  }
}

// Opaque where the headset offers it (every VR headset does); otherwise the first it offers.
void OpenXrSession::chooseBlendMode() {
  std::uint32_t count = 0;
  XrFailure::check(
      xrEnumerateEnvironmentBlendModes(instance_, system_, kStereo, 0, &count, nullptr),
      "xrEnumerateEnvironmentBlendModes");
  std::vector<XrEnvironmentBlendMode> modes(count);
  XrFailure::check(
      xrEnumerateEnvironmentBlendModes(instance_, system_, kStereo, count, &count, modes.data()),
      "xrEnumerateEnvironmentBlendModes");
  if (modes.empty()) throw XrFailure("the headset offers no environment blend mode");
  const bool opaque =
      std::find(modes.begin(), modes.end(), XR_ENVIRONMENT_BLEND_MODE_OPAQUE) != modes.end();
  blendMode_ = opaque ? XR_ENVIRONMENT_BLEND_MODE_OPAQUE : modes.front();
}

void OpenXrSession::createSession() {
  // The extension requires asking for the graphics requirements before creating the session.
  PFN_xrGetOpenGLGraphicsRequirementsKHR requirementsOf = nullptr;
  XrFailure::check(xrGetInstanceProcAddr(instance_, "xrGetOpenGLGraphicsRequirementsKHR",
                                         reinterpret_cast<PFN_xrVoidFunction*>(&requirementsOf)),
                   "xrGetInstanceProcAddr(xrGetOpenGLGraphicsRequirementsKHR)");
  auto requirements =
      xrStruct<XrGraphicsRequirementsOpenGLKHR>(XR_TYPE_GRAPHICS_REQUIREMENTS_OPENGL_KHR);
  XrFailure::check(requirementsOf(instance_, system_, &requirements),
                   "xrGetOpenGLGraphicsRequirementsKHR");
  GLint major = 0;
  GLint minor = 0;
  gl_.glGetIntegerv(GL_MAJOR_VERSION, &major);
  gl_.glGetIntegerv(GL_MINOR_VERSION, &minor);
  const XrVersion context =
      XR_MAKE_VERSION(static_cast<std::uint64_t>(major), static_cast<std::uint64_t>(minor), 0);
  if (requirements.minApiVersionSupported > context) {
    throw XrFailure(runtimeName_ + " needs a newer OpenGL than " + std::to_string(major) + "." +
                    std::to_string(minor));
  }
  std::string error;
  const std::unique_ptr<GlxGraphicsBinding> binding = GlxGraphicsBinding::ofCurrentContext(error);
  if (!binding) throw XrFailure(error);
  auto info = xrStruct<XrSessionCreateInfo>(XR_TYPE_SESSION_CREATE_INFO);
  info.next = binding->xrBinding();
  info.systemId = system_;
  XrFailure::check(xrCreateSession(instance_, &info, &session_), "xrCreateSession");
  const XrReferenceSpaceCreateInfo local = referenceSpace(XR_REFERENCE_SPACE_TYPE_LOCAL);
  XrFailure::check(xrCreateReferenceSpace(session_, &local, &local_),
                   "xrCreateReferenceSpace(LOCAL)");
  const XrReferenceSpaceCreateInfo view = referenceSpace(XR_REFERENCE_SPACE_TYPE_VIEW);
  XrFailure::check(xrCreateReferenceSpace(session_, &view, &head_), "xrCreateReferenceSpace(VIEW)");
}

void OpenXrSession::createSwapchains() {
  std::uint32_t count = 0;
  XrFailure::check(xrEnumerateSwapchainFormats(session_, 0, &count, nullptr),
                   "xrEnumerateSwapchainFormats");
  std::vector<std::int64_t> offered(count);
  XrFailure::check(xrEnumerateSwapchainFormats(session_, count, &count, offered.data()),
                   "xrEnumerateSwapchainFormats");
  const auto chosen =
      std::find_first_of(kFormats.begin(), kFormats.end(), offered.begin(), offered.end());
  if (chosen == kFormats.end())
    throw XrFailure(runtimeName_ + " offers no 8-bit RGBA swapchain format");
  for (std::size_t eye = 0; eye < 2; ++eye) {
    swapchains_[eye] = std::make_unique<XrEyeSwapchain>(gl_, session_, *chosen, eyeSizes_[eye]);
    eyeFrames_[eye] = std::make_unique<render::OffscreenFramebuffer>(gl_, eyeSizes_[eye]);
  }
}

void OpenXrSession::pollEvents() {
  auto event = xrStruct<XrEventDataBuffer>(XR_TYPE_EVENT_DATA_BUFFER);
  while (xrPollEvent(instance_, &event) == XR_SUCCESS) {
    if (event.type == XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED) {
      onStateChanged(reinterpret_cast<const XrEventDataSessionStateChanged&>(event).state);
    } else if (event.type == XR_TYPE_EVENT_DATA_INSTANCE_LOSS_PENDING) {
      ended_ = true;
    }
    event = xrStruct<XrEventDataBuffer>(XR_TYPE_EVENT_DATA_BUFFER);
  }
}

void OpenXrSession::onStateChanged(XrSessionState state) {
  if (state == XR_SESSION_STATE_READY) {
    auto begin = xrStruct<XrSessionBeginInfo>(XR_TYPE_SESSION_BEGIN_INFO);
    begin.primaryViewConfigurationType = kStereo;
    XrFailure::check(xrBeginSession(session_, &begin), "xrBeginSession");
    running_ = true;
  } else if (state == XR_SESSION_STATE_STOPPING) {
    XrFailure::check(xrEndSession(session_), "xrEndSession");
    running_ = false;
  } else if (state == XR_SESSION_STATE_EXITING || state == XR_SESSION_STATE_LOSS_PENDING) {
    running_ = false;
    ended_ = true;
  }
}

bool OpenXrSession::locate(XrTime time, HeadsetFrame& located) {
  auto info = xrStruct<XrViewLocateInfo>(XR_TYPE_VIEW_LOCATE_INFO);
  info.viewConfigurationType = kStereo;
  info.displayTime = time;
  info.space = local_;
  auto state = xrStruct<XrViewState>(XR_TYPE_VIEW_STATE);
  std::array<XrView, 2> views{xrStruct<XrView>(XR_TYPE_VIEW), xrStruct<XrView>(XR_TYPE_VIEW)};
  std::uint32_t count = 0;
  XrFailure::check(xrLocateViews(session_, &info, &state, 2, &count, views.data()),
                   "xrLocateViews");
  const XrViewStateFlags needed =
      XR_VIEW_STATE_POSITION_VALID_BIT | XR_VIEW_STATE_ORIENTATION_VALID_BIT;
  if (count != 2 || (state.viewStateFlags & needed) != needed) return false;
  for (std::size_t eye = 0; eye < 2; ++eye) {
    located.eyes[eye] = toHeadsetPose(views[eye].pose);
    located.fovs[eye] = toHeadsetFov(views[eye].fov);
  }
  auto head = xrStruct<XrSpaceLocation>(XR_TYPE_SPACE_LOCATION);
  XrFailure::check(xrLocateSpace(head_, local_, time, &head), "xrLocateSpace(VIEW)");
  const XrSpaceLocationFlags headNeeded =
      XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT;
  located.head =
      (head.locationFlags & headNeeded) == headNeeded ? toHeadsetPose(head.pose) : located.eyes[0];
  // A failed controller read leaves the hands untracked for this frame, not the session ended.
  try {
    located.hands = controllers_->read(local_, time);
  } catch (const XrFailure&) {
    located.hands = {};
  }
  return true;
}

bool OpenXrSession::frame(const EyeRenderer& render) {
  pollEvents();
  if (!running_ || ended_) return false;
  auto state = xrStruct<XrFrameState>(XR_TYPE_FRAME_STATE);
  const auto wait = xrStruct<XrFrameWaitInfo>(XR_TYPE_FRAME_WAIT_INFO);
  XrFailure::check(xrWaitFrame(session_, &wait, &state), "xrWaitFrame");
  displayPeriodMs_ = static_cast<double>(state.predictedDisplayPeriod) / 1e6;
  const auto begin = xrStruct<XrFrameBeginInfo>(XR_TYPE_FRAME_BEGIN_INFO);
  XrFailure::check(xrBeginFrame(session_, &begin), "xrBeginFrame");
  try {
    return renderAndEnd(state, render);
  } catch (...) {
    // A begun frame must be ended, or the runtime waits for it: with no layer, then rethrown.
    auto end = xrStruct<XrFrameEndInfo>(XR_TYPE_FRAME_END_INFO);
    end.displayTime = state.predictedDisplayTime;
    end.environmentBlendMode = blendMode_;
    (void)xrEndFrame(session_, &end);
    throw;
  }
}

bool OpenXrSession::renderAndEnd(const XrFrameState& state, const EyeRenderer& render) {
  std::array<XrCompositionLayerProjectionView, 2> views{};
  auto layer = xrStruct<XrCompositionLayerProjection>(XR_TYPE_COMPOSITION_LAYER_PROJECTION);
  const XrCompositionLayerBaseHeader* layers[] = {
      reinterpret_cast<const XrCompositionLayerBaseHeader*>(&layer)};
  HeadsetFrame located;
  const bool rendering =
      state.shouldRender == XR_TRUE && locate(state.predictedDisplayTime, located);
  if (rendering) {
    for (std::size_t eye = 0; eye < 2; ++eye) {
      render(located, static_cast<int>(eye), eyeFrames_[eye]->id(), eyeSizes_[eye]);
      swapchains_[eye]->submit(eyeFrames_[eye]->id());
      eyeRendered_[eye] = true;
      XrCompositionLayerProjectionView& view = views[eye];
      view = xrStruct<XrCompositionLayerProjectionView>(XR_TYPE_COMPOSITION_LAYER_PROJECTION_VIEW);
      view.pose = toXrPose(located.eyes[eye]);
      view.fov = toXrFov(located.fovs[eye]);
      view.subImage.swapchain = swapchains_[eye]->handle();
      view.subImage.imageRect.extent = {eyeSizes_[eye].x, eyeSizes_[eye].y};
    }
    layer.space = local_;
    layer.viewCount = 2;
    layer.views = views.data();
    lastFrame_ = located;
  }
  auto end = xrStruct<XrFrameEndInfo>(XR_TYPE_FRAME_END_INFO);
  end.displayTime = state.predictedDisplayTime;
  end.environmentBlendMode = blendMode_;
  end.layerCount = rendering ? 1 : 0;
  end.layers = layers;
  XrFailure::check(xrEndFrame(session_, &end), "xrEndFrame");
  return rendering;
}

void OpenXrSession::requestEnd() {
  if (!running_) {
    ended_ = true;
    return;
  }
  XrFailure::check(xrRequestExitSession(session_), "xrRequestExitSession");
}

render::OffscreenFramebuffer* OpenXrSession::eyeFrame(int eye) const {
  const auto index = static_cast<std::size_t>(eye);
  return index < 2 && eyeRendered_[index] ? eyeFrames_[index].get() : nullptr;
}

}  // namespace diaphane::xr
