#pragma once
// The XR_KHR_opengl_enable binding (XrGraphicsBindingOpenGLXlibKHR) of the GLX context current
// on this thread: display, FB config, visual, drawable and context. Built here so that no other
// file sees the X11 headers (their macros, None, Bool and Status among them, clash with Qt's).
#include <memory>
#include <string>

namespace diaphane::xr {

class GlxGraphicsBinding {
 public:
  // The binding of the current context; empty, with `error` set, when the current context is
  // not a GLX one (an EGL context on Wayland, say).
  static std::unique_ptr<GlxGraphicsBinding> ofCurrentContext(std::string& error);
  ~GlxGraphicsBinding();
  GlxGraphicsBinding(const GlxGraphicsBinding&) = delete;
  GlxGraphicsBinding& operator=(const GlxGraphicsBinding&) = delete;

  // The XrGraphicsBindingOpenGLXlibKHR, to chain into XrSessionCreateInfo::next.
  [[nodiscard]] const void* xrBinding() const;

 private:
  struct Storage;
  explicit GlxGraphicsBinding(std::unique_ptr<Storage> storage);
  std::unique_ptr<Storage> storage_;
};

}  // namespace diaphane::xr
