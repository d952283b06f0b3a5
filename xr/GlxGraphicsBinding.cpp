#include "xr/GlxGraphicsBinding.h"

// The platform headers must come before openxr_platform.h, with the platform macros set.
#include <GL/glx.h>
#include <X11/Xlib.h>
#define XR_USE_PLATFORM_XLIB
#define XR_USE_GRAPHICS_API_OPENGL
#include <openxr/openxr.h>
#include <openxr/openxr_platform.h>

#include "xr/XrStruct.h"

namespace diaphane::xr {

struct GlxGraphicsBinding::Storage {
  XrGraphicsBindingOpenGLXlibKHR binding =
      xrStruct<XrGraphicsBindingOpenGLXlibKHR>(XR_TYPE_GRAPHICS_BINDING_OPENGL_XLIB_KHR);
};

GlxGraphicsBinding::GlxGraphicsBinding(std::unique_ptr<Storage> storage)
    : storage_(std::move(storage)) {}
GlxGraphicsBinding::~GlxGraphicsBinding() = default;

const void* GlxGraphicsBinding::xrBinding() const { return &storage_->binding; }

std::unique_ptr<GlxGraphicsBinding> GlxGraphicsBinding::ofCurrentContext(std::string& error) {
  Display* display = glXGetCurrentDisplay();
  GLXContext context = glXGetCurrentContext();
  const GLXDrawable drawable = glXGetCurrentDrawable();
  if (display == nullptr || context == nullptr) {
    error = "the OpenGL context is not a GLX context (XR_KHR_opengl_enable needs GLX on Linux)";
    return nullptr;
  }
  int configId = 0;
  int screen = 0;
  glXQueryContext(display, context, GLX_FBCONFIG_ID, &configId);
  glXQueryContext(display, context, GLX_SCREEN, &screen);
  const int attributes[] = {GLX_FBCONFIG_ID, configId, 0};
  int found = 0;
  GLXFBConfig* configs = glXChooseFBConfig(display, screen, attributes, &found);
  if (configs == nullptr || found < 1) {
    if (configs != nullptr) XFree(configs);
    error = "the GLX context's FB config cannot be found";
    return nullptr;
  }
  auto storage = std::make_unique<Storage>();
  XrGraphicsBindingOpenGLXlibKHR& binding = storage->binding;
  binding.xDisplay = display;
  binding.glxFBConfig = configs[0];
  binding.glxDrawable = drawable;
  binding.glxContext = context;
  if (XVisualInfo* visual = glXGetVisualFromFBConfig(display, configs[0])) {
    binding.visualid = static_cast<std::uint32_t>(visual->visualid);
    XFree(visual);
  }
  XFree(configs);
  return std::unique_ptr<GlxGraphicsBinding>(new GlxGraphicsBinding(std::move(storage)));
}

}  // namespace diaphane::xr
