#include "ui/RenderView.h"

#include <QCoreApplication>
#include <QMenu>
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions_4_5_Core>
#include <QOpenGLVersionFunctionsFactory>
#include <QStringList>
#include <QSurfaceFormat>
#include <QWheelEvent>
#include <algorithm>
#include <cmath>

#include "render/HybridRenderer.h"
#include "render/OffscreenFramebuffer.h"
#include "ui/CrosshairOverlay.h"
#include "ui/EditId.h"
#ifdef DIAPHANE_WITH_OPENXR
#include "ui/HeadsetMirror.h"
#else
namespace diaphane::ui {
class HeadsetMirror {};  // never made: a build without OpenXR has no headset session
}  // namespace diaphane::ui
#endif
#include "model/CameraController.h"
#include "model/Case.h"
#include "model/StereoRig.h"
#include "reference/SegmentPicker.h"

namespace diaphane::ui {
namespace {

// Each slice of a frame: short enough that input is handled well within the 50 ms a user
// notices, long enough that the turns of the event loop cost little.
constexpr double kSliceMs = 8.0;
constexpr double kRefinementReportMs = 250.0;
constexpr int kClickTolerancePixels = 3;
constexpr int kWheelRunMs = 300;
constexpr double kCrosshairArmPixels = 14.0;
// While the runtime has not begun the session (or stopped it) there is no xrWaitFrame to pace
// the loop: the events are polled this often instead of spinning.
constexpr int kHeadsetIdleMs = 50;

QSurfaceFormat coreFormat() {
  QSurfaceFormat format;
  format.setVersion(4, 5);
  format.setProfile(QSurfaceFormat::CoreProfile);
  // A robust context with reset notification, where the platform offers one: after a GPU reset
  // glGetGraphicsResetStatus says so, instead of the context failing silently.
  format.setOption(QSurfaceFormat::ResetNotification);
  return format;
}

constexpr double kMiB = 1 << 20;

QString mebibytes(std::uint64_t bytes) {
  return QString::number(static_cast<double>(bytes) / kMiB, 'f', 0);
}

QOpenGLFunctions_4_5_Core* functions(QOpenGLContext* context) {
  return QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_4_5_Core>(context);
}

}  // namespace

RenderView::RenderView(QWidget* parent) : QOpenGLWidget(parent) {
  setObjectName(QStringLiteral("renderView"));
  setFormat(coreFormat());
  setMinimumSize(160, 120);
  overlay_ = new CrosshairOverlay(this);
  warningLabel_ = new QLabel(this);
  warningLabel_->setObjectName(QStringLiteral("gpuWarning"));
  warningLabel_->setWordWrap(true);
  warningLabel_->setAttribute(Qt::WA_TransparentForMouseEvents);
  warningLabel_->setStyleSheet(
      QStringLiteral("background: rgba(60, 20, 20, 200); color: #ffd0a0; padding: 4px;"));
  warningLabel_->hide();
  wheelTimer_.setSingleShot(true);
  wheelTimer_.setInterval(kWheelRunMs);
  frameTimer_.setSingleShot(true);
  frameTimer_.setInterval(0);
  connect(&frameTimer_, &QTimer::timeout, this, &RenderView::advanceFrames);
  headsetTimer_.setSingleShot(true);
  headsetTimer_.setInterval(0);
  connect(&headsetTimer_, &QTimer::timeout, this, qOverload<>(&QWidget::update));
}

RenderView::~RenderView() {
  // ~QOpenGLWidget destroys the context after this destructor has run: its aboutToBeDestroyed
  // must not reach releaseGl on a RenderView that is already gone.
  if (context() != nullptr) disconnect(context(), nullptr, this, nullptr);
  releaseGl();
}

void RenderView::releaseGl() {
  if (!renderer_ && !frames_ && !headset_) return;
  makeCurrent();
  // Its swapchains and frames live in this context.
  if (headset_)
    dropHeadset(tr("The 3D view's OpenGL context was replaced; the headset session ended."));
  frames_.reset();
  renderer_.reset();
  doneCurrent();
}

void RenderView::setCase(const Case* shownCase) {
  if (headset_) {  // it shows the case it was placed with
    makeCurrent();
    dropHeadset(tr("The headset session ended because another case was opened."));
    doneCurrent();
  }
  case_ = shownCase;
  uploaded_ = false;
  wasReset_ = false;
  picker_.reset();
  crosshair_.reset();
  overlay_->setArms({});
  showCamera(case_ != nullptr ? case_->visualState.camera : std::nullopt);
}

void RenderView::showCamera(const std::optional<Camera>& camera) {
  followsDefault_ = !camera.has_value();
  camera_ = camera ? *camera : defaultCamera();
  refresh();
}

void RenderView::setRendererSettings(const render::RendererSettings& settings) {
  settings_ = settings;
  if (renderer_) renderer_->setSettings(settings_);
  refresh();
}

void RenderView::setStereo(render::StereoMode mode, double interpupillaryMm) {
  if (mode == stereoMode_ && interpupillaryMm == interpupillaryMm_) return;
  stereoMode_ = mode;
  interpupillaryMm_ = interpupillaryMm;
  refresh();
}

// Only the overlay moves: the frame itself does not change, so it is not rendered again.
void RenderView::setCrosshair(const glm::dvec3& patient) {
  crosshair_ = patient;
  placeCrosshair();
}

double RenderView::aspect() const {
  return height() > 0 ? static_cast<double>(width()) / height() : 1.0;
}

// Side by side each eye has half the width: the case is framed for that.
double RenderView::framingAspect() const {
  return stereoMode_ == render::StereoMode::SideBySide ? aspect() / 2.0 : aspect();
}

Camera RenderView::defaultCamera() const {
  if (case_ == nullptr) return Camera{};
  return *Camera::named("anterior", case_->sceneBounds(), framingAspect());
}

void RenderView::goToStandardView(const QString& name, const QString& label) {
  if (case_ == nullptr) return;
  const auto named = Camera::named(name.toStdString(), case_->sceneBounds(), framingAspect());
  if (!named) return;
  camera_ = *named;
  refresh();
  emit cameraEdited(camera_, tr("View from %1").arg(label), EditId::kNone, 0);
}

glm::dmat4 RenderView::viewProjection(double viewportAspect) const {
  return camera_.projection(viewportAspect, case_->sceneBounds()) * camera_.view();
}

void RenderView::initializeGL() {
  // A destroyed context (the widget moved to another top-level window, or the window's surface
  // went away) takes every GL object with it: release ours while it is still current, and
  // initializeGL builds them again in the new one.
  connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &RenderView::releaseGl,
          Qt::DirectConnection);
  buildGl();
}

// The renderer (shaders, buffers, textures) new in the current context; the case is uploaded
// and classified again by the next frame.
void RenderView::buildGl() {
  if (auto* gl = functions(context())) {
    const auto glText = [gl](GLenum name) {
      return QString::fromLatin1(reinterpret_cast<const char*>(gl->glGetString(name)));
    };
    glDescription_ = QStringLiteral("%1, %2, %3")
                         .arg(glText(GL_VENDOR), glText(GL_RENDERER), glText(GL_VERSION));
  }
  try {
    renderer_ = std::make_unique<render::HybridRenderer>();
    renderer_->setSettings(settings_);
    frames_ = std::make_unique<ProgressiveFrames>(*functions(context()), *renderer_);
    error_.clear();
  } catch (const std::exception& failure) {
    error_ = tr("The 3D view needs OpenGL 4.5: %1").arg(QString::fromUtf8(failure.what()));
  }
  uploaded_ = false;
  ++glBuilds_;
}

// After a GPU reset the context and all its objects are lost for good (GL_KHR_robustness): a new
// context is needed. Qt 6's QOpenGLWidget makes one only when its window changes, so the view
// sends itself the event a reparent sends; outside paintGL, since it destroys the current context.
void RenderView::recoverFromReset() {
  wasReset_ = true;
  QMetaObject::invokeMethod(this, &RenderView::recreateContext, Qt::QueuedConnection);
}

void RenderView::recreateContext() {
  // QOpenGLWidget::event: the old context is destroyed (aboutToBeDestroyed: releaseGl), and a
  // visible widget initialises a new one at once (initializeGL: buildGl).
  QEvent windowChanged(QEvent::WindowChangeInternal);
  QCoreApplication::sendEvent(this, &windowChanged);
  refresh();
}

void RenderView::uploadIfNeeded() {
  if (uploaded_ || !renderer_ || case_ == nullptr) return;
  frames_->reset();  // the frame shown is of what was uploaded before
  if (!renderer_->setCase(*case_) && !renderer_->gpuMemoryFailure()) {
    error_ =
        tr("The volume cannot be shown: %1").arg(QString::fromStdString(renderer_->sceneError()));
  }
  uploaded_ = true;
}

glm::ivec2 RenderView::deviceSize() const {
  const qreal ratio = devicePixelRatioF();
  return {std::max(1, static_cast<int>(std::lround(width() * ratio))),
          std::max(1, static_cast<int>(std::lround(height() * ratio)))};
}

// Shows the frame there is, and sets the frames going when what the view shows has changed;
// the frames themselves are rendered outside paintGL, in slices (advanceFrames).
void RenderView::paintGL() {
  auto* gl = functions(context());
  gl->glClearColor(0.0F, 0.0F, 0.0F, 1.0F);
  gl->glClear(GL_COLOR_BUFFER_BIT);
  if (!renderer_ || case_ == nullptr) return;
  if (followsDefault_) camera_ = defaultCamera();
  if (headset_) {
    uploadIfNeeded();
    paintHeadsetFrame(deviceSize());
    updateGpuWarning();
    return;
  }
  frames_->present(defaultFramebufferObject(), deviceSize());
  refresh();  // a resize, or the first paint
}

void RenderView::refresh() {
  if (headset_) {
    update();  // headset frames are painted
    return;
  }
  if (!frameTimer_.isActive()) frameTimer_.start();
}

ProgressiveFrames::Inputs RenderView::frameInputs() const {
  ProgressiveFrames::Inputs inputs;
  inputs.state = case_->visualState;
  inputs.camera = followsDefault_ ? defaultCamera() : camera_;
  inputs.scene = case_->sceneBounds();
  inputs.viewSize = deviceSize();
  inputs.settings = settings_;
  inputs.stereo = stereoMode_;
  inputs.interpupillaryMm = interpupillaryMm_;
  return inputs;
}

// One slice of the frames; the next follows on the next turn of the event loop until the frame
// shown is the full-quality frame of what the view shows.
void RenderView::advanceFrames() {
  if (!renderer_ || !frames_ || case_ == nullptr || headset_ || !isVisible()) return;
  makeCurrent();
  uploadIfNeeded();
  const ProgressiveFrames::Inputs inputs = frameInputs();
  const ProgressiveFrames::Step step = frames_->advance(inputs, kSliceMs);
  const bool reset = renderer_->contextWasReset();
  doneCurrent();
  if (reset) {
    recoverFromReset();
    return;
  }
  if (step == ProgressiveFrames::Step::Idle) return;
  frameTimer_.start();
  if (step == ProgressiveFrames::Step::Working) {
    reportRefinement();
    return;
  }
  statistics_ = frames_->statistics();
  lastFrameSize_ = frames_->shownSize();
  // The overlay moves in the same repaint as the frame: each repaint of the window composes the
  // 3D view into it again.
  placeCrosshair();
  update();
  updateGpuWarning();
  const bool converged = frames_->converged(inputs);
  emit frameRendered(statistics_);
  emit frameShown(frames_->shownInputsAtMs(), converged);
  if (converged) emit frameConverged();
}

// Each report repaints the status bar, and every repaint of the window composes the 3D view
// into it again: reported a few times a second, and not for the short interactive frames.
void RenderView::reportRefinement() {
  if (!frames_->refining() || refinementReport_.elapsedMs() < kRefinementReportMs) return;
  refinementReport_.restart();
  emit refining(frames_->progress(), frames_->shownQuality());
}

FrameQuality RenderView::shownQuality() const {
  return frames_ ? frames_->shownQuality() : FrameQuality{};
}

bool RenderView::isConverged() const {
  return frames_ != nullptr && case_ != nullptr && frames_->converged(frameInputs());
}

void RenderView::setFrameBudget(double milliseconds) {
  if (frames_) frames_->quality().setBudget(milliseconds);
}

#ifdef DIAPHANE_WITH_OPENXR
QString RenderView::startHeadset() {
  if (headset_) return {};
  if (!renderer_ || case_ == nullptr) return tr("Open a case first.");
  makeCurrent();
  frames_->drop();  // the headset renders with the view's renderer now
  try {
    headset_ = std::make_unique<HeadsetMirror>(*functions(context()));
  } catch (const std::exception& failure) {
    doneCurrent();
    return tr("The headset session cannot start: %1").arg(QString::fromUtf8(failure.what()));
  }
  doneCurrent();
  dragFrom_.reset();
  update();
  return {};
}

int RenderView::headsetQualityLevel() const {
  return headset_ ? static_cast<int>(headset_->budget().level()) : -1;
}

void RenderView::stopHeadset() {
  if (!headset_) return;
  makeCurrent();
  try {
    headset_->requestEnd();
  } catch (const std::exception& failure) {
    endHeadset(QString::fromUtf8(failure.what()));
  }
  doneCurrent();
  update();
}

// One headset frame, the head camera, and the mirror; the GL context is current (paintGL).
void RenderView::paintHeadsetFrame(glm::ivec2 size) {
  try {
    headset_->frame(*renderer_, settings_, *case_, camera_);
  } catch (const std::exception& failure) {
    endHeadset(QString::fromUtf8(failure.what()));
    return;
  }
  if (const auto head = headset_->headCamera(camera_.viewAngleDegrees)) {
    camera_ = *head;
    followsDefault_ = false;
  }
  headset_->mirror(defaultFramebufferObject(), size, stereoMode_ == render::StereoMode::SideBySide);
  lastFrameSize_ = size;
  statistics_ = headset_->statistics();
  if (headset_->ended()) {
    endHeadset({});
    return;
  }
  placeCrosshair();
  headsetTimer_.start(headset_->running() ? 0 : kHeadsetIdleMs);
  const HeadsetActions actions = headset_->takeActions(*case_);
  emit frameRendered(statistics_);
  // The edits run the undo stack and the panels: after paintGL, not inside it.
  QMetaObject::invokeMethod(
      this,
      [this, actions] {
        if (actions.roi) emit headsetRoiMoved(*actions.roi, actions.roiGrabStarted);
        if (actions.segmentToHide >= 0) emit headsetHidSegment(actions.segmentToHide);
        if (actions.undo) emit headsetUndoRequested();
      },
      Qt::QueuedConnection);
}

// The session's GL objects go with it; the context is current (paintGL or stopHeadset).
void RenderView::endHeadset(const QString& error) {
  const bool moved = headset_ && headset_->headCamera(camera_.viewAngleDegrees).has_value();
  headset_.reset();
  headsetTimer_.stop();
  update();
  // Queued: the window's slots push an edit and probe the runtime again, not inside paintGL.
  QMetaObject::invokeMethod(
      this,
      [this, moved, error, camera = camera_] {
        if (moved) emit cameraEdited(camera, tr("Headset view"), EditId::kNone, 0);
        emit headsetEnded(error);
      },
      Qt::QueuedConnection);
}
#else
QString RenderView::startHeadset() {
  return tr("This build of Diaphane has no OpenXR support (built with DIAPHANE_WITH_OPENXR off).");
}
void RenderView::stopHeadset() {}
int RenderView::headsetQualityLevel() const { return -1; }
void RenderView::paintHeadsetFrame(glm::ivec2) {}
void RenderView::endHeadset(const QString&) {}
#endif

// A session that cannot go on (the context or the case went away): no head view is kept. The
// context is current; the end is reported once control is back in the event loop (and not at
// all once the view is destroyed).
void RenderView::dropHeadset(const QString& why) {
  headset_.reset();
  headsetTimer_.stop();
  QMetaObject::invokeMethod(
      this, [this, why] { emit headsetEnded(why); }, Qt::QueuedConnection);
}

void RenderView::updateGpuWarning() {
  const QString warning = describeGpuLimits();
  const bool changed = warning != gpuWarning_;
  gpuWarning_ = warning;
  warningLabel_->setText(warning);
  warningLabel_->setVisible(!warning.isEmpty());
  warningLabel_->setFixedWidth(std::max(1, width()));  // across the top of the view, as it is now
  warningLabel_->adjustSize();
  warningLabel_->move(0, 0);
  if (changed) emit gpuWarningChanged(warning);
}

// What the GPU could not hold, one sentence each; empty when it holds everything.
QString RenderView::describeGpuLimits() const {
  QStringList lines;
  if (wasReset_) lines << tr("The graphics driver reset the GPU; the 3D view was rebuilt.");
  if (const auto& resampled = renderer_->volumeResampling()) {
    lines << tr("The volume (%1 × %2 × %3) is larger than the GPU can hold; it is shown resampled "
                "to %4 × %5 × %6.")
                 .arg(resampled->original.x)
                 .arg(resampled->original.y)
                 .arg(resampled->original.z)
                 .arg(resampled->shown.x)
                 .arg(resampled->shown.y)
                 .arg(resampled->shown.z);
  }
  if (const auto& failure = renderer_->gpuMemoryFailure()) {
    const QString size = mebibytes(failure->bytes);
    switch (failure->resource) {
      case render::GpuResource::VolumeTexture:
        lines << tr("The GPU ran out of memory for the volume texture (%1 MiB): the volume is not "
                    "shown.")
                     .arg(size);
        break;
      case render::GpuResource::NodeBuffer:
        lines << tr("The GPU ran out of memory for the fragment lists (%1 MiB): fewer transparent "
                    "layers fit.")
                     .arg(size);
        break;
      case render::GpuResource::FrameTargets:
        lines << tr("The GPU ran out of memory for the frame buffers (%1 MiB): the 3D view cannot "
                    "be drawn at this size.")
                     .arg(size);
        break;
    }
  }
  return lines.join(QLatin1Char('\n'));
}

// The crosshair point as a small cross of the three patient axes, over the frame (over each
// eye's half side by side).
void RenderView::placeCrosshair() {
  if (case_ == nullptr) return;
  if (followsDefault_) camera_ = defaultCamera();
  std::vector<std::pair<QLineF, QColor>> arms;
  const std::array<std::pair<glm::dvec3, QColor>, 3> axes{
      {{{1.0, 0.0, 0.0}, QColor(255, 80, 80)},
       {{0.0, 1.0, 0.0}, QColor(80, 255, 80)},
       {{0.0, 0.0, 1.0}, QColor(90, 160, 255)}}};
  for (const Viewport& viewport : crosshair_ ? viewports() : std::vector<Viewport>{}) {
    const auto centre = toViewport(*crosshair_, viewport);
    for (const auto& [axis, color] : axes) {
      const auto tip = centre ? toViewport(*crosshair_ + axis, viewport) : std::nullopt;
      if (!tip) continue;
      QPointF direction = *tip - *centre;
      const double length = std::hypot(direction.x(), direction.y());
      if (length < 1e-9) continue;
      direction *= kCrosshairArmPixels / length;
      arms.emplace_back(QLineF(*centre - direction, *centre + direction), color);
    }
  }
  overlay_->resize(size());
  overlay_->setArms(std::move(arms));
}

// The eyes' viewports follow StereoCompositor::eyeSize, in widget units.
std::vector<RenderView::Viewport> RenderView::viewports() const {
  const Bounds scene = case_->sceneBounds();
  const QRectF whole(0.0, 0.0, width(), height());
  if (stereoMode_ != render::StereoMode::SideBySide) return {{viewProjection(aspect()), whole}};
  const double half = width() / 2.0;
  const double eyeAspect = height() > 0 ? half / height() : 1.0;
  std::vector<Viewport> both;
  for (const Eye eye : {Eye::Left, Eye::Right}) {
    const EyeView view = StereoRig::eye(camera_, eye, interpupillaryMm_, eyeAspect, scene);
    const double left = eye == Eye::Left ? 0.0 : half;
    both.push_back({view.projection * view.view, QRectF(left, 0.0, half, height())});
  }
  return both;
}

std::optional<QPointF> RenderView::toViewport(const glm::dvec3& patient, const Viewport& viewport) {
  const glm::dvec4 clip = viewport.viewProjection * glm::dvec4(patient, 1.0);
  if (clip.w <= 0.0) return std::nullopt;  // behind the camera
  const glm::dvec3 ndc = glm::dvec3(clip) / clip.w;
  const QRectF& rect = viewport.rect;
  return QPointF(rect.left() + (ndc.x + 1.0) * 0.5 * rect.width(),
                 rect.top() + (1.0 - ndc.y) * 0.5 * rect.height());
}

std::optional<QPointF> RenderView::toWidget(const glm::dvec3& patient) const {
  if (case_ == nullptr || width() <= 0 || height() <= 0) return std::nullopt;
  return toViewport(patient, viewports().front());
}

int RenderView::segmentAt(QPointF widgetPoint, glm::dvec3* point) {
  if (case_ == nullptr || case_->segments.empty() || width() <= 0 || height() <= 0) return -1;
  if (!picker_) picker_ = std::make_unique<reference::SegmentPicker>(*case_);
  const std::vector<Viewport> all = viewports();
  const auto within = std::find_if(all.begin(), all.end(),
                                   [&](const Viewport& v) { return v.rect.contains(widgetPoint); });
  const Viewport& viewport = within != all.end() ? *within : all.front();
  // The picker counts pixels from the bottom-left of the viewport, as GL does.
  const QRectF& rect = viewport.rect;
  const glm::dvec2 pixel(widgetPoint.x() - rect.left(), rect.bottom() - widgetPoint.y());
  const glm::ivec2 extent(static_cast<int>(std::lround(rect.width())),
                          static_cast<int>(std::lround(rect.height())));
  const auto pick = picker_->pick(case_->visualState, pixel, extent, viewport.viewProjection);
  if (!pick) return -1;
  if (point != nullptr) *point = pick->point;
  return static_cast<int>(pick->segment);
}

QImage RenderView::renderImage(QSize size) {
  if (case_ == nullptr || size.isEmpty()) return {};
  makeCurrent();
  if (!renderer_) {
    doneCurrent();
    return {};
  }
  uploadIfNeeded();
  frames_->drop();  // the renderer draws the export; the frames start their frame again
  const glm::ivec2 extent(size.width(), size.height());
  render::OffscreenFramebuffer target(*functions(context()), extent);
  const glm::dmat4 projection =
      camera_.projection(static_cast<double>(extent.x) / extent.y, case_->sceneBounds());
  renderer_->render(case_->visualState, camera_.view(), projection, target.id(), extent);
  const std::vector<std::uint8_t> pixels = target.readRgba8TopDown();
  doneCurrent();
  refresh();
  return QImage(pixels.data(), extent.x, extent.y, extent.x * 4, QImage::Format_RGBA8888)
      .convertedTo(QImage::Format_RGB32);
}

void RenderView::mousePressEvent(QMouseEvent* event) {
  if (case_ == nullptr || headset_) return;  // the head moves the camera
  const bool panning =
      event->button() == Qt::RightButton || event->button() == Qt::MiddleButton ||
      (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
  if (!panning && event->button() != Qt::LeftButton) return;
  drag_ = panning ? Drag::Pan : Drag::Orbit;
  dragFrom_ = event->position().toPoint();
  pressedAt_ = *dragFrom_;
  dragged_ = false;
}

void RenderView::mouseMoveEvent(QMouseEvent* event) {
  if (!dragFrom_) return;
  const QPoint now = event->position().toPoint();
  if (!dragged_ && (now - pressedAt_).manhattanLength() <= kClickTolerancePixels) return;
  dragged_ = true;
  followsDefault_ = false;  // from now on the view is the user's, not the default framing
  const QPoint delta = now - *dragFrom_;
  const glm::dvec2 pixels(delta.x(), delta.y());
  camera_ = drag_ == Drag::Orbit ? CameraController::orbit(camera_, pixels)
                                 : CameraController::pan(camera_, pixels, height());
  dragFrom_ = now;
  refresh();
}

void RenderView::mouseReleaseEvent(QMouseEvent* event) {
  if (!dragFrom_) return;
  dragFrom_.reset();
  if (!dragged_) {
    finishClick(event);
    return;
  }
  refresh();  // the refinement to full quality follows
  const bool orbiting = drag_ == Drag::Orbit;
  emit cameraEdited(camera_, orbiting ? tr("Rotate view") : tr("Pan view"),
                    orbiting ? EditId::kCameraOrbit : EditId::kCameraPan, EditId::nextEditSerial());
}

void RenderView::finishClick(QMouseEvent* event) {
  glm::dvec3 point(0.0);
  const int segment = segmentAt(event->position(), &point);
  if (event->button() == Qt::LeftButton) {
    emit segmentPicked(segment, point);
  } else if (event->button() == Qt::RightButton && segment >= 0) {
    emit segmentPicked(segment, point);
    showSegmentMenu(segment, event->globalPosition().toPoint());
  }
}

void RenderView::showSegmentMenu(int segment, QPoint globalPosition) {
  QMenu menu(this);
  const QString name =
      QString::fromStdString(case_->segments[static_cast<std::size_t>(segment)].name);
  menu.addAction(tr("Hide %1").arg(name), this,
                 [this, segment] { emit hideSegmentRequested(segment); });
  menu.exec(globalPosition);
}

void RenderView::wheelEvent(QWheelEvent* event) {
  event->accept();
  if (case_ == nullptr || headset_) return;
  const double steps = event->angleDelta().y() / 120.0;
  if (steps == 0.0) return;
  // A run of wheel steps (none more than kWheelRunMs apart) is one history entry.
  if (!wheelTimer_.isActive()) editSerial_ = EditId::nextEditSerial();
  wheelTimer_.start();
  followsDefault_ = false;
  camera_ = CameraController::zoom(camera_, steps);
  refresh();
  emit cameraEdited(camera_, tr("Zoom view"), EditId::kCameraZoom, editSerial_);
}

}  // namespace diaphane::ui
