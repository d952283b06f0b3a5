#include "render/OffscreenGlContext.h"

#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QSurfaceFormat>

namespace diaphane::render {
namespace {

QSurfaceFormat coreFormat() {
  QSurfaceFormat format;
  format.setVersion(4, 5);
  format.setProfile(QSurfaceFormat::CoreProfile);
  format.setRenderableType(QSurfaceFormat::OpenGL);
  // Reset notification where the platform offers it (HybridRenderer::contextWasReset); Qt falls
  // back to a plain context where it does not, as on llvmpipe's GLX.
  format.setOption(QSurfaceFormat::ResetNotification);
  return format;
}

}  // namespace

OffscreenGlContext::OffscreenGlContext()
    : surface_(std::make_unique<QOffscreenSurface>()),
      context_(std::make_unique<QOpenGLContext>()) {
  surface_->setFormat(coreFormat());
  surface_->create();
  context_->setFormat(coreFormat());
  if (!context_->create()) {
    error_ = "cannot create an OpenGL context";
    return;
  }
  const QSurfaceFormat actual = context_->format();
  if (actual.version() < qMakePair(4, 5) || actual.profile() != QSurfaceFormat::CoreProfile) {
    error_ = "OpenGL 4.5 core is not available (got " + std::to_string(actual.majorVersion()) +
             "." + std::to_string(actual.minorVersion()) + ")";
    return;
  }
  if (!makeCurrent()) {
    error_ = "cannot make the OpenGL context current";
    return;
  }
  queryLimits();
  valid_ = true;
}

OffscreenGlContext::~OffscreenGlContext() {
  if (context_) context_->doneCurrent();
}

bool OffscreenGlContext::makeCurrent() { return context_->makeCurrent(surface_.get()); }

QOpenGLFunctions_4_5_Core* OffscreenGlContext::functions() const {
  return QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(context_.get());
}

void OffscreenGlContext::queryLimits() {
  if (auto* gl = functions()) limits_ = GlLimits::query(*gl);
}

}  // namespace diaphane::render
