#include "RenderView.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

#include "HybridRenderer.h"
#include "OffscreenFramebuffer.h"
#include "model/Case.h"

namespace diaphane::ui {
namespace {

constexpr double kDegreesPerPixel = 0.4;
constexpr int kInteractiveDivisor = 2;

QSurfaceFormat coreFormat() {
  QSurfaceFormat format;
  format.setVersion(4, 5);
  format.setProfile(QSurfaceFormat::CoreProfile);
  return format;
}

QOpenGLFunctions_4_5_Core* functions(QOpenGLContext* context) {
  return QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(context);
}

}  // namespace

RenderView::RenderView(QWidget* parent) : QOpenGLWidget(parent) {
  setObjectName(QStringLiteral("renderView"));
  setFormat(coreFormat());
  setMinimumSize(320, 240);
}

RenderView::~RenderView() { releaseGl(); }

void RenderView::releaseGl() {
  if (!renderer_ && !interactiveTarget_) return;
  makeCurrent();
  interactiveTarget_.reset();
  renderer_.reset();
  doneCurrent();
}

void RenderView::setCase(const Case* shownCase) {
  case_ = shownCase;
  uploaded_ = false;
  resetCamera();
  update();
}

void RenderView::resetCamera() {
  if (case_ == nullptr) return;
  const double aspect = height() > 0 ? static_cast<double>(width()) / height() : 1.0;
  if (case_->visualState.camera) camera_ = *case_->visualState.camera;
  else camera_ = *Camera::named("anterior", case_->sceneBounds(), aspect);
}

void RenderView::initializeGL() {
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &RenderView::releaseGl,
          Qt::DirectConnection);
  try {
    renderer_ = std::make_unique<render::HybridRenderer>();
    error_.clear();
  } catch (const std::exception& failure) {
    error_ = tr("The 3D view needs OpenGL 4.5: %1").arg(QString::fromUtf8(failure.what()));
  }
  uploaded_ = false;
}

void RenderView::uploadIfNeeded() {
  if (uploaded_ || !renderer_ || case_ == nullptr) return;
  if (!renderer_->setCase(*case_)) {
    error_ = tr("The volume cannot be shown: %1").arg(QString::fromStdString(renderer_->sceneError()));
  }
  uploaded_ = true;
}

void RenderView::paintGL() {
  auto* gl = functions(context());
  gl->glClearColor(0.0F, 0.0F, 0.0F, 1.0F);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  if (!renderer_ || case_ == nullptr) return;
  uploadIfNeeded();
  const qreal ratio = devicePixelRatioF();
  const glm::ivec2 size(std::max(1, static_cast<int>(std::lround(width() * ratio))),
                        std::max(1, static_cast<int>(std::lround(height() * ratio))));
  renderScaled(size, dragFrom_ ? kInteractiveDivisor : 1);
  statistics_ = renderer_->statistics();
  emit frameRendered(statistics_);
}

// Renders at size / divisor and scales the frame up to the widget's framebuffer.
void RenderView::renderScaled(glm::ivec2 fullSize, int divisor) {
  const double aspect = static_cast<double>(fullSize.x) / fullSize.y;
  const glm::dmat4 projection = camera_.projection(aspect, case_->sceneBounds());
  if (divisor == 1) {
    renderer_->render(case_->visualState, camera_.view(), projection, defaultFramebufferObject(), fullSize);
    return;
  }
  const glm::ivec2 small = glm::max(fullSize / divisor, glm::ivec2(1));
  auto* gl = functions(context());
  if (!interactiveTarget_ || interactiveTarget_->size() != small) {
    interactiveTarget_ = std::make_unique<render::OffscreenFramebuffer>(*gl, small);
  }
  renderer_->render(case_->visualState, camera_.view(), projection, interactiveTarget_->id(), small);
  gl->glBlitNamedFramebuffer(interactiveTarget_->id(), defaultFramebufferObject(), 0, 0, small.x,
                             small.y, 0, 0, fullSize.x, fullSize.y, GL_COLOR_BUFFER_BIT, GL_LINEAR);
}

void RenderView::orbit(QPoint delta) {
  const glm::dvec3 offset = camera_.position - camera_.focalPoint;
  const glm::dvec3 up = glm::normalize(camera_.viewUp);
  const glm::dvec3 right = glm::normalize(glm::cross(-offset, up));
  glm::dmat4 rotation = glm::rotate(glm::dmat4(1.0), glm::radians(-delta.x() * kDegreesPerPixel), up);
  rotation = glm::rotate(rotation, glm::radians(-delta.y() * kDegreesPerPixel), right);
  camera_.position = camera_.focalPoint + glm::dvec3(rotation * glm::dvec4(offset, 0.0));
  camera_.viewUp = glm::normalize(glm::dvec3(rotation * glm::dvec4(up, 0.0)));
}

void RenderView::mousePressEvent(QMouseEvent* event) {
  if (event->button() == Qt::LeftButton) dragFrom_ = event->position().toPoint();
}

void RenderView::mouseMoveEvent(QMouseEvent* event) {
  if (!dragFrom_) return;
  const QPoint now = event->position().toPoint();
  orbit(now - *dragFrom_);
  dragFrom_ = now;
  update();
}

void RenderView::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton) return;
  dragFrom_.reset();
  update();  // the full-resolution frame
}

void RenderView::wheelEvent(QWheelEvent* event) {
  const double steps = event->angleDelta().y() / 120.0;
  const glm::dvec3 offset = camera_.position - camera_.focalPoint;
  camera_.position = camera_.focalPoint + offset * std::pow(0.9, steps);
  update();
}

}  // namespace diaphane::ui
