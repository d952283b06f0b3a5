// A test double of an OpenXR runtime: the smallest runtime the Khronos loader accepts through
// XR_RUNTIME_JSON, enough for Diaphane's instance, system, session, swapchain and frame code
// paths. It is a test library (tests/CMakeLists.txt), never installed or shipped.
// - One head-mounted system with two eyes (TestXrRuntimeControl sets the head pose, eye
//   separation, fields of view and image size, or takes the headset away).
// - Sessions follow the specification's life cycle (IDLE, READY, SYNCHRONIZED, VISIBLE,
//   FOCUSED; STOPPING, IDLE, EXITING after xrRequestExitSession), queued as events.
// - Swapchain images are GL textures made in the application's context, which must be current
//   (it is the one named in the session's GLX binding); xrEndFrame reads back the image each
//   projection view names, so a test can compare what the headset would show.
// - Actions: paths, action sets, actions, suggested bindings per interaction profile, attaching,
//   action spaces and boolean states; the controllers connected are one profile
//   (TestXrRuntimeControl::controllerProfile), so bindings suggested for others do not reach them.
// - Calls the specification does not allow in the session's state are answered with its error
//   and recorded in TestXrRuntimeControl::violations.
#include <GL/glx.h>
#define XR_USE_PLATFORM_XLIB
#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include <algorithm>
#include <cstring>
#include <deque>
#include <memory>
#include <string>
#include <vector>

#include "TestXrRuntimeControl.h"

namespace {

// The loader's negotiation structures (OpenXR loader specification, "Runtime Interface
// Negotiation"); Debian's libopenxr-dev does not ship loader_interfaces.h.
enum TestLoaderInterfaceStruct { kLoaderInfo = 1, kRuntimeRequest = 3 };
struct TestNegotiateLoaderInfo {
  int structType;
  std::uint32_t structVersion;
  std::size_t structSize;
  std::uint32_t minInterfaceVersion;
  std::uint32_t maxInterfaceVersion;
  XrVersion minApiVersion;
  XrVersion maxApiVersion;
};
struct TestNegotiateRuntimeRequest {
  int structType;
  std::uint32_t structVersion;
  std::size_t structSize;
  std::uint32_t runtimeInterfaceVersion;
  XrVersion runtimeApiVersion;
  PFN_xrGetInstanceProcAddr getInstanceProcAddr;
};

constexpr XrSystemId kSystem = 1;
constexpr std::int64_t kSrgb8Alpha8 = 0x8C43;
constexpr std::int64_t kRgba8 = 0x8058;
constexpr std::uint32_t kImagesPerSwapchain = 3;

TestXrRuntimeControl& control() {
  static TestXrRuntimeControl state;
  return state;
}

XrResult violation(const std::string& what, XrResult result) {
  control().violations.push_back(what);
  return result;
}

// GL entry points, from the application's GL implementation (glDeleteTextures is GL 1.1, so
// glext.h has no pointer type for it).
using DeleteTexturesFunction = void (*)(GLsizei, const GLuint*);
struct TestGl {
  PFNGLCREATETEXTURESPROC createTextures = nullptr;
  PFNGLTEXTURESTORAGE2DPROC textureStorage2D = nullptr;
  DeleteTexturesFunction deleteTextures = nullptr;
  PFNGLGETTEXTUREIMAGEPROC getTextureImage = nullptr;
};

template <typename Function>
Function glFunction(const char* name) {
  return reinterpret_cast<Function>(glXGetProcAddressARB(reinterpret_cast<const GLubyte*>(name)));
}

struct TestAction;

struct TestInstance {
  bool askedGraphicsRequirements = false;
  std::vector<std::string> paths;  // XrPath n is paths[n - 1]
  // Suggested bindings per interaction profile: (action, input path).
  std::vector<std::pair<std::string, std::vector<std::pair<TestAction*, std::string>>>> bindings;
  bool actionSetsAttached = false;
  std::deque<XrSessionState> events;
  XrSession eventSession = XR_NULL_HANDLE;
};

struct TestSession {
  TestInstance* instance = nullptr;
  GLXContext context = nullptr;
  XrSessionState state = XR_SESSION_STATE_IDLE;
  bool running = false;
  bool frameWaited = false;
  bool frameBegun = false;
  std::int64_t time = 0;
  TestGl gl;
};

struct TestSwapchain {
  TestSession* session = nullptr;
  std::int64_t format = 0;
  std::int32_t width = 0;
  std::int32_t height = 0;
  std::vector<GLuint> images;
  std::uint32_t next = 0;
  std::deque<std::uint32_t> acquired;
  bool waited = false;
  std::int32_t lastReleased = -1;
};

enum class TestSpaceKind { Local, View, Action };
struct TestSpace {
  TestSpaceKind kind = TestSpaceKind::Local;
  TestAction* action = nullptr;  // an action space: the pose action and hand it follows
  XrPath hand = XR_NULL_PATH;
};

struct TestActionSet {
  TestInstance* instance = nullptr;
  std::vector<TestAction*> actions;  // destroyed with the set
};

struct TestAction {
  TestActionSet* set = nullptr;
  std::string name;
  XrActionType type = XR_ACTION_TYPE_BOOLEAN_INPUT;
  std::vector<XrPath> hands;
};

template <typename Object, typename Handle>
Object* object(Handle handle) {
  return reinterpret_cast<Object*>(handle);
}

template <typename Handle, typename Object>
Handle handleOf(Object* pointer) {
  return reinterpret_cast<Handle>(pointer);
}

void queue(TestSession& session, XrSessionState state) {
  session.instance->events.push_back(state);
}

// --- the eyes ----------------------------------------------------------------------------------

XrVector3f rotate(const XrQuaternionf& q, const XrVector3f& v) {
  // v + 2 w (q × v) + 2 q × (q × v)
  const XrVector3f u{q.x, q.y, q.z};
  const auto cross = [](const XrVector3f& a, const XrVector3f& b) {
    return XrVector3f{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
  };
  const XrVector3f t = cross(u, v);
  const XrVector3f t2{2.0F * t.x, 2.0F * t.y, 2.0F * t.z};
  const XrVector3f c = cross(u, t2);
  return {v.x + q.w * t2.x + c.x, v.y + q.w * t2.y + c.y, v.z + q.w * t2.z + c.z};
}

XrPosef eyePose(int eye) {
  const TestXrRuntimeControl& state = control();
  const float side = eye == 0 ? -0.5F : 0.5F;
  const XrVector3f offset =
      rotate(state.head.orientation, {side * state.eyeSeparationMetres, 0.0F, 0.0F});
  XrPosef pose = state.head;
  pose.position = {pose.position.x + offset.x, pose.position.y + offset.y,
                   pose.position.z + offset.z};
  return pose;
}

// --- instance ----------------------------------------------------------------------------------

XrResult XRAPI_CALL enumerateInstanceExtensionProperties(const char*, std::uint32_t capacity,
                                                         std::uint32_t* count,
                                                         XrExtensionProperties* properties) {
  *count = 1;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 1) return XR_ERROR_SIZE_INSUFFICIENT;
  std::strncpy(properties[0].extensionName, XR_KHR_OPENGL_ENABLE_EXTENSION_NAME,
               XR_MAX_EXTENSION_NAME_SIZE - 1);
  properties[0].extensionVersion = XR_KHR_opengl_enable_SPEC_VERSION;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL createInstance(const XrInstanceCreateInfo* info, XrInstance* instance) {
  bool openGl = false;
  for (std::uint32_t i = 0; i < info->enabledExtensionCount; ++i) {
    if (std::strcmp(info->enabledExtensionNames[i], XR_KHR_OPENGL_ENABLE_EXTENSION_NAME) == 0)
      openGl = true;
    else
      return XR_ERROR_EXTENSION_NOT_PRESENT;
  }
  if (!openGl)
    return violation("xrCreateInstance without XR_KHR_opengl_enable", XR_ERROR_VALIDATION_FAILURE);
  control().applicationName = info->applicationInfo.applicationName;
  *instance = handleOf<XrInstance>(new TestInstance);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL destroyInstance(XrInstance instance) {
  delete object<TestInstance>(instance);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL getInstanceProperties(XrInstance, XrInstanceProperties* properties) {
  properties->runtimeVersion = XR_MAKE_VERSION(0, 1, 0);
  std::strncpy(properties->runtimeName, "Diaphane test runtime (test double)",
               XR_MAX_RUNTIME_NAME_SIZE - 1);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL pollEvent(XrInstance handle, XrEventDataBuffer* buffer) {
  TestInstance* instance = object<TestInstance>(handle);
  if (instance->events.empty()) return XR_EVENT_UNAVAILABLE;
  auto* changed = reinterpret_cast<XrEventDataSessionStateChanged*>(buffer);
  changed->type = XR_TYPE_EVENT_DATA_SESSION_STATE_CHANGED;
  changed->next = nullptr;
  changed->session = instance->eventSession;
  changed->state = instance->events.front();
  changed->time = 0;
  instance->events.pop_front();
  if (auto* session = object<TestSession>(instance->eventSession)) session->state = changed->state;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL resultToString(XrInstance, XrResult value,
                                   char buffer[XR_MAX_RESULT_STRING_SIZE]) {
  std::snprintf(buffer, XR_MAX_RESULT_STRING_SIZE, "XrResult %d", static_cast<int>(value));
  return XR_SUCCESS;
}

XrResult XRAPI_CALL structureTypeToString(XrInstance, XrStructureType value,
                                          char buffer[XR_MAX_STRUCTURE_NAME_SIZE]) {
  std::snprintf(buffer, XR_MAX_STRUCTURE_NAME_SIZE, "XrStructureType %d", static_cast<int>(value));
  return XR_SUCCESS;
}

// --- system --------------------------------------------------------------------------------------

XrResult XRAPI_CALL getSystem(XrInstance, const XrSystemGetInfo* info, XrSystemId* system) {
  if (info->formFactor != XR_FORM_FACTOR_HEAD_MOUNTED_DISPLAY || control().noHeadset) {
    return XR_ERROR_FORM_FACTOR_UNAVAILABLE;
  }
  *system = kSystem;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL getSystemProperties(XrInstance, XrSystemId system,
                                        XrSystemProperties* properties) {
  if (system != kSystem) return XR_ERROR_SYSTEM_INVALID;
  properties->systemId = kSystem;
  std::strncpy(properties->systemName, "Test headset", XR_MAX_SYSTEM_NAME_SIZE - 1);
  properties->graphicsProperties.maxLayerCount = 1;
  properties->graphicsProperties.maxSwapchainImageWidth = 4096;
  properties->graphicsProperties.maxSwapchainImageHeight = 4096;
  properties->trackingProperties.orientationTracking = XR_TRUE;
  properties->trackingProperties.positionTracking = XR_TRUE;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL enumerateViewConfigurations(XrInstance, XrSystemId, std::uint32_t capacity,
                                                std::uint32_t* count,
                                                XrViewConfigurationType* types) {
  *count = 1;
  if (capacity >= 1) types[0] = XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL enumerateViewConfigurationViews(XrInstance, XrSystemId,
                                                    XrViewConfigurationType type,
                                                    std::uint32_t capacity, std::uint32_t* count,
                                                    XrViewConfigurationView* views) {
  if (type != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO)
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  for (std::uint32_t i = 0; i < 2; ++i) {
    views[i].recommendedImageRectWidth = views[i].maxImageRectWidth = control().eyeWidth;
    views[i].recommendedImageRectHeight = views[i].maxImageRectHeight = control().eyeHeight;
    views[i].recommendedSwapchainSampleCount = views[i].maxSwapchainSampleCount = 1;
  }
  return XR_SUCCESS;
}

XrResult XRAPI_CALL enumerateEnvironmentBlendModes(XrInstance, XrSystemId, XrViewConfigurationType,
                                                   std::uint32_t capacity, std::uint32_t* count,
                                                   XrEnvironmentBlendMode* modes) {
  *count = 1;
  if (capacity >= 1) modes[0] = XR_ENVIRONMENT_BLEND_MODE_OPAQUE;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL getOpenGlGraphicsRequirements(XrInstance handle, XrSystemId,
                                                  XrGraphicsRequirementsOpenGLKHR* requirements) {
  object<TestInstance>(handle)->askedGraphicsRequirements = true;
  requirements->minApiVersionSupported = XR_MAKE_VERSION(4, 5, 0);
  requirements->maxApiVersionSupported = XR_MAKE_VERSION(4, 6, 0);
  return XR_SUCCESS;
}

// --- session -------------------------------------------------------------------------------------

XrResult XRAPI_CALL createSession(XrInstance handle, const XrSessionCreateInfo* info,
                                  XrSession* session) {
  TestInstance* instance = object<TestInstance>(handle);
  if (!instance->askedGraphicsRequirements) {
    return violation("xrCreateSession before xrGetOpenGLGraphicsRequirementsKHR",
                     XR_ERROR_GRAPHICS_REQUIREMENTS_CALL_MISSING);
  }
  const auto* binding = static_cast<const XrGraphicsBindingOpenGLXlibKHR*>(info->next);
  if (binding == nullptr || binding->type != XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR) {
    return violation("xrCreateSession without an Xlib OpenGL binding",
                     XR_ERROR_GRAPHICS_DEVICE_INVALID);
  }
  if (binding->glxContext == nullptr || binding->glxContext != glXGetCurrentContext() ||
      binding->xDisplay == nullptr || binding->glxFBConfig == nullptr) {
    return violation("xrCreateSession with a binding that is not the current GLX context",
                     XR_ERROR_GRAPHICS_DEVICE_INVALID);
  }
  auto created = std::make_unique<TestSession>();
  created->instance = instance;
  created->context = binding->glxContext;
  created->gl.createTextures = glFunction<PFNGLCREATETEXTURESPROC>("glCreateTextures");
  created->gl.textureStorage2D = glFunction<PFNGLTEXTURESTORAGE2DPROC>("glTextureStorage2D");
  created->gl.deleteTextures = glFunction<DeleteTexturesFunction>("glDeleteTextures");
  created->gl.getTextureImage = glFunction<PFNGLGETTEXTUREIMAGEPROC>("glGetTextureImage");
  *session = handleOf<XrSession>(created.release());
  instance->eventSession = *session;
  queue(*object<TestSession>(*session), XR_SESSION_STATE_IDLE);
  queue(*object<TestSession>(*session), XR_SESSION_STATE_READY);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL destroySession(XrSession handle) {
  TestSession* session = object<TestSession>(handle);
  if (session->instance->eventSession == handle) {
    session->instance->eventSession = XR_NULL_HANDLE;
    session->instance->events.clear();
  }
  delete session;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL beginSession(XrSession handle, const XrSessionBeginInfo* info) {
  TestSession* session = object<TestSession>(handle);
  if (session->running)
    return violation("xrBeginSession on a running session", XR_ERROR_SESSION_RUNNING);
  if (session->state != XR_SESSION_STATE_READY)
    return violation("xrBeginSession before READY", XR_ERROR_SESSION_NOT_READY);
  if (info->primaryViewConfigurationType != XR_VIEW_CONFIGURATION_TYPE_PRIMARY_STEREO) {
    return XR_ERROR_VIEW_CONFIGURATION_TYPE_UNSUPPORTED;
  }
  session->running = true;
  queue(*session, XR_SESSION_STATE_SYNCHRONIZED);
  queue(*session, XR_SESSION_STATE_VISIBLE);
  queue(*session, XR_SESSION_STATE_FOCUSED);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL requestExitSession(XrSession handle) {
  TestSession* session = object<TestSession>(handle);
  if (!session->running)
    return violation("xrRequestExitSession on a session not running", XR_ERROR_SESSION_NOT_RUNNING);
  queue(*session, XR_SESSION_STATE_VISIBLE);
  queue(*session, XR_SESSION_STATE_SYNCHRONIZED);
  queue(*session, XR_SESSION_STATE_STOPPING);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL endSession(XrSession handle) {
  TestSession* session = object<TestSession>(handle);
  if (!session->running)
    return violation("xrEndSession on a session not running", XR_ERROR_SESSION_NOT_RUNNING);
  if (session->state != XR_SESSION_STATE_STOPPING)
    return violation("xrEndSession before STOPPING", XR_ERROR_SESSION_NOT_STOPPING);
  session->running = false;
  queue(*session, XR_SESSION_STATE_IDLE);
  queue(*session, XR_SESSION_STATE_EXITING);
  return XR_SUCCESS;
}

// --- spaces --------------------------------------------------------------------------------------

XrResult XRAPI_CALL enumerateReferenceSpaces(XrSession, std::uint32_t capacity,
                                             std::uint32_t* count, XrReferenceSpaceType* spaces) {
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  spaces[0] = XR_REFERENCE_SPACE_TYPE_VIEW;
  spaces[1] = XR_REFERENCE_SPACE_TYPE_LOCAL;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL createReferenceSpace(XrSession, const XrReferenceSpaceCreateInfo* info,
                                         XrSpace* space) {
  auto* created = new TestSpace;
  if (info->referenceSpaceType == XR_REFERENCE_SPACE_TYPE_VIEW)
    created->kind = TestSpaceKind::View;
  else if (info->referenceSpaceType != XR_REFERENCE_SPACE_TYPE_LOCAL) {
    delete created;
    return XR_ERROR_REFERENCE_SPACE_UNSUPPORTED;
  }
  *space = handleOf<XrSpace>(created);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL destroySpace(XrSpace space) {
  delete object<TestSpace>(space);
  return XR_SUCCESS;
}

const TestXrHand* boundHand(const TestAction& action, XrPath hand, const char* component);

XrResult XRAPI_CALL locateSpace(XrSpace space, XrSpace base, XrTime, XrSpaceLocation* location) {
  const TestSpace* located = object<TestSpace>(space);
  if (located->kind == TestSpaceKind::Action) {
    const TestXrHand* hand = boundHand(*located->action, located->hand, "/pose");
    const bool valid =
        hand != nullptr && hand->tracked && object<TestSpace>(base)->kind == TestSpaceKind::Local;
    location->locationFlags =
        valid ? (XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT)
              : 0;
    location->pose = valid ? hand->pose : XrPosef{{0.0F, 0.0F, 0.0F, 1.0F}, {0.0F, 0.0F, 0.0F}};
    return XR_SUCCESS;
  }
  const bool headInLocal = object<TestSpace>(space)->kind == TestSpaceKind::View &&
                           object<TestSpace>(base)->kind == TestSpaceKind::Local;
  location->locationFlags =
      headInLocal
          ? (XR_SPACE_LOCATION_POSITION_VALID_BIT | XR_SPACE_LOCATION_ORIENTATION_VALID_BIT |
             XR_SPACE_LOCATION_POSITION_TRACKED_BIT | XR_SPACE_LOCATION_ORIENTATION_TRACKED_BIT)
          : 0;
  location->pose = control().head;
  return XR_SUCCESS;
}

// --- swapchains ----------------------------------------------------------------------------------

XrResult XRAPI_CALL enumerateSwapchainFormats(XrSession, std::uint32_t capacity,
                                              std::uint32_t* count, std::int64_t* formats) {
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  formats[0] = kSrgb8Alpha8;
  formats[1] = kRgba8;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL createSwapchain(XrSession handle, const XrSwapchainCreateInfo* info,
                                    XrSwapchain* swapchain) {
  TestSession* session = object<TestSession>(handle);
  if (info->format != kSrgb8Alpha8 && info->format != kRgba8)
    return XR_ERROR_SWAPCHAIN_FORMAT_UNSUPPORTED;
  if (glXGetCurrentContext() != session->context) {
    return violation("xrCreateSwapchain without the session's GL context current",
                     XR_ERROR_GRAPHICS_DEVICE_INVALID);
  }
  auto* created = new TestSwapchain;
  created->session = session;
  created->format = info->format;
  created->width = static_cast<std::int32_t>(info->width);
  created->height = static_cast<std::int32_t>(info->height);
  created->images.resize(kImagesPerSwapchain);
  session->gl.createTextures(GL_TEXTURE_2D, kImagesPerSwapchain, created->images.data());
  for (GLuint image : created->images) {
    session->gl.textureStorage2D(image, 1, static_cast<GLenum>(info->format), created->width,
                                 created->height);
  }
  *swapchain = handleOf<XrSwapchain>(created);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL destroySwapchain(XrSwapchain handle) {
  TestSwapchain* swapchain = object<TestSwapchain>(handle);
  swapchain->session->gl.deleteTextures(static_cast<GLsizei>(swapchain->images.size()),
                                        swapchain->images.data());
  delete swapchain;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL enumerateSwapchainImages(XrSwapchain handle, std::uint32_t capacity,
                                             std::uint32_t* count,
                                             XrSwapchainImageBaseHeader* images) {
  TestSwapchain* swapchain = object<TestSwapchain>(handle);
  *count = static_cast<std::uint32_t>(swapchain->images.size());
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < *count) return XR_ERROR_SIZE_INSUFFICIENT;
  auto* gl = reinterpret_cast<XrSwapchainImageOpenGLKHR*>(images);
  for (std::uint32_t i = 0; i < *count; ++i) {
    if (gl[i].type != XR_TYPE_SWAPCHAIN_IMAGE_OPENGL_KHR) return XR_ERROR_VALIDATION_FAILURE;
    gl[i].image = swapchain->images[i];
  }
  return XR_SUCCESS;
}

XrResult XRAPI_CALL acquireSwapchainImage(XrSwapchain handle, const XrSwapchainImageAcquireInfo*,
                                          std::uint32_t* index) {
  TestSwapchain* swapchain = object<TestSwapchain>(handle);
  if (swapchain->acquired.size() >= swapchain->images.size()) {
    return violation("xrAcquireSwapchainImage with every image acquired",
                     XR_ERROR_CALL_ORDER_INVALID);
  }
  *index = swapchain->next;
  swapchain->acquired.push_back(swapchain->next);
  swapchain->next = (swapchain->next + 1) % static_cast<std::uint32_t>(swapchain->images.size());
  return XR_SUCCESS;
}

XrResult XRAPI_CALL waitSwapchainImage(XrSwapchain handle, const XrSwapchainImageWaitInfo*) {
  TestSwapchain* swapchain = object<TestSwapchain>(handle);
  if (swapchain->acquired.empty() || swapchain->waited) {
    return violation("xrWaitSwapchainImage without an acquired image", XR_ERROR_CALL_ORDER_INVALID);
  }
  swapchain->waited = true;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL releaseSwapchainImage(XrSwapchain handle, const XrSwapchainImageReleaseInfo*) {
  TestSwapchain* swapchain = object<TestSwapchain>(handle);
  if (!swapchain->waited)
    return violation("xrReleaseSwapchainImage before xrWaitSwapchainImage",
                     XR_ERROR_CALL_ORDER_INVALID);
  swapchain->lastReleased = static_cast<std::int32_t>(swapchain->acquired.front());
  swapchain->acquired.pop_front();
  swapchain->waited = false;
  return XR_SUCCESS;
}

// --- paths and actions
// -----------------------------------------------------------------------------

TestInstance* instanceOfSession(XrSession session) {
  return object<TestSession>(session)->instance;
}

XrResult XRAPI_CALL stringToPath(XrInstance handle, const char* text, XrPath* path) {
  TestInstance* instance = object<TestInstance>(handle);
  if (text == nullptr || text[0] != '/') return XR_ERROR_PATH_FORMAT_INVALID;
  const auto found = std::find(instance->paths.begin(), instance->paths.end(), text);
  if (found == instance->paths.end()) instance->paths.emplace_back(text);
  *path = static_cast<XrPath>(std::find(instance->paths.begin(), instance->paths.end(), text) -
                              instance->paths.begin() + 1);
  return XR_SUCCESS;
}

const std::string* pathText(const TestInstance& instance, XrPath path) {
  if (path == XR_NULL_PATH || path > instance.paths.size()) return nullptr;
  return &instance.paths[path - 1];
}

XrResult XRAPI_CALL pathToString(XrInstance handle, XrPath path, std::uint32_t capacity,
                                 std::uint32_t* count, char* buffer) {
  const std::string* text = pathText(*object<TestInstance>(handle), path);
  if (text == nullptr) return XR_ERROR_PATH_INVALID;
  *count = static_cast<std::uint32_t>(text->size() + 1);
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < *count) return XR_ERROR_SIZE_INSUFFICIENT;
  std::memcpy(buffer, text->c_str(), *count);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL createActionSet(XrInstance handle, const XrActionSetCreateInfo*,
                                    XrActionSet* set) {
  TestInstance* instance = object<TestInstance>(handle);
  if (instance->actionSetsAttached)
    return violation("xrCreateActionSet after attaching", XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  auto* created = new TestActionSet;
  created->instance = instance;
  *set = handleOf<XrActionSet>(created);
  return XR_SUCCESS;
}

// The actions of a set are destroyed with it (the specification's rule).
XrResult XRAPI_CALL destroyActionSet(XrActionSet handle) {
  TestActionSet* set = object<TestActionSet>(handle);
  for (TestAction* action : set->actions) delete action;
  delete set;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL createAction(XrActionSet set, const XrActionCreateInfo* info,
                                 XrAction* action) {
  auto* created = new TestAction;
  created->set = object<TestActionSet>(set);
  created->name = info->actionName;
  created->type = info->actionType;
  created->hands.assign(info->subactionPaths, info->subactionPaths + info->countSubactionPaths);
  created->set->actions.push_back(created);
  *action = handleOf<XrAction>(created);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL destroyAction(XrAction handle) {
  TestAction* action = object<TestAction>(handle);
  auto& actions = action->set->actions;
  actions.erase(std::remove(actions.begin(), actions.end(), action), actions.end());
  delete action;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL suggestBindings(XrInstance handle,
                                    const XrInteractionProfileSuggestedBinding* suggested) {
  TestInstance* instance = object<TestInstance>(handle);
  if (instance->actionSetsAttached) {
    return violation("xrSuggestInteractionProfileBindings after attaching",
                     XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  }
  const std::string* profile = pathText(*instance, suggested->interactionProfile);
  if (profile == nullptr) return XR_ERROR_PATH_INVALID;
  std::vector<std::pair<TestAction*, std::string>> bindings;
  for (std::uint32_t i = 0; i < suggested->countSuggestedBindings; ++i) {
    const std::string* input = pathText(*instance, suggested->suggestedBindings[i].binding);
    if (input == nullptr || input->rfind("/user/hand/", 0) != 0) return XR_ERROR_PATH_UNSUPPORTED;
    bindings.emplace_back(object<TestAction>(suggested->suggestedBindings[i].action), *input);
  }
  instance->bindings.emplace_back(*profile, std::move(bindings));
  control().suggestedProfiles.push_back(*profile);
  return XR_SUCCESS;
}

XrResult XRAPI_CALL attachActionSets(XrSession session, const XrSessionActionSetsAttachInfo*) {
  TestInstance* instance = instanceOfSession(session);
  if (instance->actionSetsAttached)
    return violation("xrAttachSessionActionSets twice", XR_ERROR_ACTIONSETS_ALREADY_ATTACHED);
  instance->actionSetsAttached = true;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL createActionSpace(XrSession session, const XrActionSpaceCreateInfo* info,
                                      XrSpace* space) {
  if (!instanceOfSession(session)->actionSetsAttached) {
    return violation("xrCreateActionSpace before attaching", XR_ERROR_ACTIONSET_NOT_ATTACHED);
  }
  auto* created = new TestSpace;
  created->kind = TestSpaceKind::Action;
  created->action = object<TestAction>(info->action);
  created->hand = info->subactionPath;
  *space = handleOf<XrSpace>(created);
  return XR_SUCCESS;
}

// The input of the connected controller that `action` is bound to for `hand`; empty when none.
std::string boundInput(const TestAction& action, XrPath hand) {
  const TestInstance& instance = *action.set->instance;
  const std::string* handText = pathText(instance, hand);
  if (handText == nullptr) return {};
  for (const auto& [profile, bindings] : instance.bindings) {
    if (profile != control().controllerProfile) continue;
    for (const auto& [bound, input] : bindings) {
      if (bound == &action && input.rfind(*handText + "/", 0) == 0) return input;
    }
  }
  return {};
}

// The controller whose input holding `component` is bound to `action` for `hand`, or null.
const TestXrHand* boundHand(const TestAction& action, XrPath hand, const char* component) {
  const std::string input = boundInput(action, hand);
  if (input.find(component) == std::string::npos) return nullptr;
  return &control().hands[input.rfind("/user/hand/left/", 0) == 0 ? 0 : 1];
}

XrResult XRAPI_CALL syncActions(XrSession handle, const XrActionsSyncInfo*) {
  TestSession* session = object<TestSession>(handle);
  if (!session->instance->actionSetsAttached)
    return violation("xrSyncActions before attaching", XR_ERROR_ACTIONSET_NOT_ATTACHED);
  return session->state == XR_SESSION_STATE_FOCUSED ? XR_SUCCESS : XR_SESSION_NOT_FOCUSED;
}

XrResult XRAPI_CALL getActionStateBoolean(XrSession, const XrActionStateGetInfo* info,
                                          XrActionStateBoolean* state) {
  const TestAction& action = *object<TestAction>(info->action);
  if (action.type != XR_ACTION_TYPE_BOOLEAN_INPUT) return XR_ERROR_ACTION_TYPE_MISMATCH;
  const std::string input = boundInput(action, info->subactionPath);
  const std::size_t index = input.rfind("/user/hand/left/", 0) == 0 ? 0 : 1;
  const TestXrHand& hand = control().hands[index];
  bool value = false;
  if (input.find("/squeeze/") != std::string::npos)
    value = hand.squeeze;
  else if (input.find("/trigger/") != std::string::npos ||
           input.find("/select/") != std::string::npos)
    value = hand.trigger;
  else
    value = hand.button;
  state->isActive = !input.empty() && hand.tracked ? XR_TRUE : XR_FALSE;
  state->currentState = state->isActive == XR_TRUE && value ? XR_TRUE : XR_FALSE;
  state->changedSinceLastSync = XR_FALSE;
  state->lastChangeTime = 0;
  return XR_SUCCESS;
}

// --- frames --------------------------------------------------------------------------------------

bool showsFrames(const TestSession& session) {
  return session.state == XR_SESSION_STATE_VISIBLE || session.state == XR_SESSION_STATE_FOCUSED;
}

XrResult XRAPI_CALL waitFrame(XrSession handle, const XrFrameWaitInfo*, XrFrameState* state) {
  TestSession* session = object<TestSession>(handle);
  if (!session->running)
    return violation("xrWaitFrame on a session not running", XR_ERROR_SESSION_NOT_RUNNING);
  session->time += control().displayPeriodNanoseconds;
  session->frameWaited = true;
  state->predictedDisplayTime = session->time;
  state->predictedDisplayPeriod = control().displayPeriodNanoseconds;
  state->shouldRender = showsFrames(*session) ? XR_TRUE : XR_FALSE;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL beginFrame(XrSession handle, const XrFrameBeginInfo*) {
  TestSession* session = object<TestSession>(handle);
  if (!session->frameWaited)
    return violation("xrBeginFrame without xrWaitFrame", XR_ERROR_CALL_ORDER_INVALID);
  if (session->frameBegun)
    violation("xrBeginFrame with the previous frame not ended", XR_FRAME_DISCARDED);
  session->frameWaited = false;
  session->frameBegun = true;
  return XR_SUCCESS;
}

XrResult XRAPI_CALL locateViews(XrSession, const XrViewLocateInfo* info, XrViewState* state,
                                std::uint32_t capacity, std::uint32_t* count, XrView* views) {
  *count = 2;
  if (capacity == 0) return XR_SUCCESS;
  if (capacity < 2) return XR_ERROR_SIZE_INSUFFICIENT;
  if (object<TestSpace>(info->space)->kind != TestSpaceKind::Local)
    return XR_ERROR_VALIDATION_FAILURE;
  state->viewStateFlags = XR_VIEW_STATE_POSITION_VALID_BIT | XR_VIEW_STATE_ORIENTATION_VALID_BIT |
                          XR_VIEW_STATE_POSITION_TRACKED_BIT |
                          XR_VIEW_STATE_ORIENTATION_TRACKED_BIT;
  for (int eye = 0; eye < 2; ++eye) {
    views[eye].pose = eyePose(eye);
    views[eye].fov = control().fov[static_cast<std::size_t>(eye)];
  }
  return XR_SUCCESS;
}

TestXrSubmittedView readBack(const XrCompositionLayerProjectionView& view) {
  TestXrSubmittedView submitted;
  submitted.pose = view.pose;
  submitted.fov = view.fov;
  const TestSwapchain* swapchain = object<TestSwapchain>(view.subImage.swapchain);
  submitted.width = view.subImage.imageRect.extent.width;
  submitted.height = view.subImage.imageRect.extent.height;
  const auto rowBytes = static_cast<std::size_t>(swapchain->width) * 4;
  std::vector<std::uint8_t> bottomUp(rowBytes * static_cast<std::size_t>(swapchain->height));
  const GLuint image = swapchain->images[static_cast<std::size_t>(swapchain->lastReleased)];
  swapchain->session->gl.getTextureImage(image, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                                         static_cast<GLsizei>(bottomUp.size()), bottomUp.data());
  submitted.rgbaTopDown.resize(bottomUp.size());
  for (std::int32_t row = 0; row < swapchain->height; ++row) {
    std::copy_n(
        bottomUp.begin() + static_cast<std::ptrdiff_t>(
                               rowBytes * static_cast<std::size_t>(swapchain->height - 1 - row)),
        rowBytes,
        submitted.rgbaTopDown.begin() +
            static_cast<std::ptrdiff_t>(rowBytes * static_cast<std::size_t>(row)));
  }
  return submitted;
}

XrResult XRAPI_CALL endFrame(XrSession handle, const XrFrameEndInfo* info) {
  TestSession* session = object<TestSession>(handle);
  if (!session->frameBegun)
    return violation("xrEndFrame without xrBeginFrame", XR_ERROR_CALL_ORDER_INVALID);
  session->frameBegun = false;
  if (info->environmentBlendMode != XR_ENVIRONMENT_BLEND_MODE_OPAQUE)
    return XR_ERROR_ENVIRONMENT_BLEND_MODE_UNSUPPORTED;
  if (info->layerCount == 0) return XR_SUCCESS;
  if (info->layerCount != 1 || info->layers[0]->type != XR_TYPE_COMPOSITION_LAYER_PROJECTION) {
    return violation("xrEndFrame with layers other than one projection layer",
                     XR_ERROR_LAYER_INVALID);
  }
  const auto* layer = reinterpret_cast<const XrCompositionLayerProjection*>(info->layers[0]);
  if (layer->viewCount != 2)
    return violation("a projection layer without two views", XR_ERROR_VALIDATION_FAILURE);
  std::vector<TestXrSubmittedView> views;
  for (std::uint32_t i = 0; i < 2; ++i) {
    const TestSwapchain* swapchain = object<TestSwapchain>(layer->views[i].subImage.swapchain);
    if (swapchain == nullptr || swapchain->lastReleased < 0 || !swapchain->acquired.empty()) {
      return violation("a projection view whose swapchain image was not released",
                       XR_ERROR_LAYER_INVALID);
    }
    views.push_back(readBack(layer->views[i]));
  }
  control().lastViews = std::move(views);
  ++control().framesSubmitted;
  return XR_SUCCESS;
}

// --- dispatch ------------------------------------------------------------------------------------

XrResult XRAPI_CALL getInstanceProcAddr(XrInstance instance, const char* name,
                                        PFN_xrVoidFunction* function);

struct TestEntry {
  const char* name;
  PFN_xrVoidFunction function;
  bool withoutInstance;
};

template <typename Function>
PFN_xrVoidFunction entry(Function function) {
  return reinterpret_cast<PFN_xrVoidFunction>(function);
}

const std::vector<TestEntry>& entries() {
  static const std::vector<TestEntry> all{
      {"xrGetInstanceProcAddr", entry(&getInstanceProcAddr), true},
      {"xrEnumerateInstanceExtensionProperties", entry(&enumerateInstanceExtensionProperties),
       true},
      {"xrCreateInstance", entry(&createInstance), true},
      {"xrDestroyInstance", entry(&destroyInstance), false},
      {"xrGetInstanceProperties", entry(&getInstanceProperties), false},
      {"xrPollEvent", entry(&pollEvent), false},
      {"xrResultToString", entry(&resultToString), false},
      {"xrStructureTypeToString", entry(&structureTypeToString), false},
      {"xrGetSystem", entry(&getSystem), false},
      {"xrGetSystemProperties", entry(&getSystemProperties), false},
      {"xrEnumerateViewConfigurations", entry(&enumerateViewConfigurations), false},
      {"xrEnumerateViewConfigurationViews", entry(&enumerateViewConfigurationViews), false},
      {"xrEnumerateEnvironmentBlendModes", entry(&enumerateEnvironmentBlendModes), false},
      {"xrGetOpenGLGraphicsRequirementsKHR", entry(&getOpenGlGraphicsRequirements), false},
      {"xrCreateSession", entry(&createSession), false},
      {"xrDestroySession", entry(&destroySession), false},
      {"xrBeginSession", entry(&beginSession), false},
      {"xrEndSession", entry(&endSession), false},
      {"xrRequestExitSession", entry(&requestExitSession), false},
      {"xrEnumerateReferenceSpaces", entry(&enumerateReferenceSpaces), false},
      {"xrCreateReferenceSpace", entry(&createReferenceSpace), false},
      {"xrDestroySpace", entry(&destroySpace), false},
      {"xrLocateSpace", entry(&locateSpace), false},
      {"xrEnumerateSwapchainFormats", entry(&enumerateSwapchainFormats), false},
      {"xrCreateSwapchain", entry(&createSwapchain), false},
      {"xrDestroySwapchain", entry(&destroySwapchain), false},
      {"xrEnumerateSwapchainImages", entry(&enumerateSwapchainImages), false},
      {"xrAcquireSwapchainImage", entry(&acquireSwapchainImage), false},
      {"xrWaitSwapchainImage", entry(&waitSwapchainImage), false},
      {"xrReleaseSwapchainImage", entry(&releaseSwapchainImage), false},
      {"xrWaitFrame", entry(&waitFrame), false},
      {"xrBeginFrame", entry(&beginFrame), false},
      {"xrEndFrame", entry(&endFrame), false},
      {"xrLocateViews", entry(&locateViews), false},
      {"xrStringToPath", entry(&stringToPath), false},
      {"xrPathToString", entry(&pathToString), false},
      {"xrCreateActionSet", entry(&createActionSet), false},
      {"xrDestroyActionSet", entry(&destroyActionSet), false},
      {"xrCreateAction", entry(&createAction), false},
      {"xrDestroyAction", entry(&destroyAction), false},
      {"xrSuggestInteractionProfileBindings", entry(&suggestBindings), false},
      {"xrAttachSessionActionSets", entry(&attachActionSets), false},
      {"xrCreateActionSpace", entry(&createActionSpace), false},
      {"xrSyncActions", entry(&syncActions), false},
      {"xrGetActionStateBoolean", entry(&getActionStateBoolean), false},
  };
  return all;
}

XrResult XRAPI_CALL getInstanceProcAddr(XrInstance instance, const char* name,
                                        PFN_xrVoidFunction* function) {
  for (const TestEntry& candidate : entries()) {
    if (std::strcmp(candidate.name, name) != 0) continue;
    if (instance == XR_NULL_HANDLE && !candidate.withoutInstance) break;
    *function = candidate.function;
    return XR_SUCCESS;
  }
  *function = nullptr;
  return instance == XR_NULL_HANDLE ? XR_ERROR_HANDLE_INVALID : XR_ERROR_FUNCTION_UNSUPPORTED;
}

}  // namespace

extern "C" __attribute__((visibility("default"))) TestXrRuntimeControl*
diaphaneTestXrRuntimeControl() {
  return &control();
}

extern "C" __attribute__((visibility("default"))) XrResult xrNegotiateLoaderRuntimeInterface(
    const TestNegotiateLoaderInfo* loaderInfo, TestNegotiateRuntimeRequest* request) {
  if (loaderInfo == nullptr || request == nullptr || loaderInfo->structType != kLoaderInfo ||
      request->structType != kRuntimeRequest || loaderInfo->minInterfaceVersion > 1 ||
      loaderInfo->maxInterfaceVersion < 1) {
    return XR_ERROR_INITIALIZATION_FAILED;
  }
  request->runtimeInterfaceVersion = 1;
  request->runtimeApiVersion = XR_CURRENT_API_VERSION;
  request->getInstanceProcAddr = &getInstanceProcAddr;
  return XR_SUCCESS;
}
