#pragma once
// Loads a case in a worker thread, so that the window stays responsive and the user can cancel.
// Results come back on the GUI thread through the signals.
#include <QObject>
#include <QStringList>
#include <atomic>
#include <memory>

#include "model/Case.h"
#include "model/Diagnostic.h"

class QThread;

namespace diaphane::ui {

class CaseLoadTask : public QObject {
  Q_OBJECT
 public:
  explicit CaseLoadTask(QStringList paths, QObject* parent = nullptr);
  ~CaseLoadTask() override;

  void start();
  void cancel() { cancelled_ = true; }
  // Blocks until the worker is done; for tests and for shutting down.
  bool wait(int milliseconds);

 signals:
  void progressed(int percent);
  void loaded(std::shared_ptr<diaphane::Case> loadedCase,
              std::vector<diaphane::Diagnostic> warnings);
  void failed(diaphane::Diagnostic error);

 private:
  void run();

  QStringList paths_;
  QThread* thread_ = nullptr;
  std::atomic<bool> cancelled_{false};
};

}  // namespace diaphane::ui
