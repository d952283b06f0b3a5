#include "ui/CaseLoadTask.h"

#include <QThread>

#include "geometry/MeshLevels.h"
#include "io/CaseLoader.h"
#include "model/Diagnostics.h"
#include "model/LoadError.h"

namespace diaphane::ui {

CaseLoadTask::CaseLoadTask(QStringList paths, QObject* parent)
    : QObject(parent), paths_(std::move(paths)) {
  qRegisterMetaType<std::shared_ptr<diaphane::Case>>();
  qRegisterMetaType<std::vector<diaphane::Diagnostic>>();
  qRegisterMetaType<diaphane::Diagnostic>();
}

CaseLoadTask::~CaseLoadTask() {
  if (thread_ != nullptr) {
    cancel();
    thread_->wait();
  }
}

void CaseLoadTask::start() {
  thread_ = QThread::create([this] { run(); });
  thread_->setParent(this);
  thread_->start();
}

bool CaseLoadTask::wait(int milliseconds) {
  return thread_ == nullptr || thread_->wait(QDeadlineTimer(milliseconds));
}

void CaseLoadTask::run() {
  std::vector<std::string> paths;
  for (const QString& path : paths_) paths.push_back(path.toStdString());
  LoadOptions options;
  options.progress = [this](double fraction) {
    emit progressed(static_cast<int>(fraction * 100.0));
    return !cancelled_.load();
  };
  Diagnostics diagnostics;
  try {
    auto result = std::make_shared<Case>(CaseLoader::open(paths, diagnostics, options));
    if (cancelled_) throw LoadError(Diagnostic::of<DiagnosticCode::Cancelled>(paths.front()));
    // The coarser mesh levels the view's interactive frames draw (RenderView).
    MeshLevels::buildFor(*result, options.threadCount());
    if (cancelled_) throw LoadError(Diagnostic::of<DiagnosticCode::Cancelled>(paths.front()));
    emit loaded(std::move(result), diagnostics.items());
  } catch (const LoadError& error) {
    emit failed(error.diagnostic());
  } catch (const std::exception& error) {
    emit failed(Diagnostic::of<DiagnosticCode::Malformed>(paths.front(), {"reason", error.what()}));
  }
}

}  // namespace diaphane::ui
