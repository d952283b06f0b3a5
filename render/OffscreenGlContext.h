#pragma once
// An OpenGL 4.5 core context on a QOffscreenSurface, for tests, the command line and the
// benchmarks. Needs a platform with GL (xcb under Xvfb here; Qt's "offscreen" has none).
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFunctions_4_5_Core>
#include <memory>
#include <string>

#include "render/GlLimits.h"

namespace diaphane::render {

class OffscreenGlContext {
 public:
  OffscreenGlContext();
  ~OffscreenGlContext();
  OffscreenGlContext(const OffscreenGlContext&) = delete;
  OffscreenGlContext& operator=(const OffscreenGlContext&) = delete;

  // False when no 4.5 core context could be made; error() says why.
  [[nodiscard]] bool isValid() const { return valid_; }
  [[nodiscard]] const std::string& error() const { return error_; }
  [[nodiscard]] bool makeCurrent();
  [[nodiscard]] GlLimits limits() const { return limits_; }
  [[nodiscard]] QOpenGLContext* context() const { return context_.get(); }
  // The context's GL 4.5 core functions; null when it is not valid.
  [[nodiscard]] QOpenGLFunctions_4_5_Core* functions() const;

 private:
  void queryLimits();

  std::unique_ptr<QOffscreenSurface> surface_;
  std::unique_ptr<QOpenGLContext> context_;
  GlLimits limits_;
  bool valid_ = false;
  std::string error_;
};

}  // namespace diaphane::render
