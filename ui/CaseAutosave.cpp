#include "ui/CaseAutosave.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QRandomGenerator>
#include <QStandardPaths>
#include <QUndoStack>
#include <nlohmann/json.hpp>

#include "io/CaseFile.h"
#include "model/Case.h"
#include "model/LoadError.h"
#include "ui/DiagnosticText.h"
#include "util/AtomicFileWriter.h"

namespace diaphane::ui {
namespace {

// Unique among the sessions of this machine: the process id, and a random part for the windows
// of one process and for a process id that comes round again.
QString newSessionId() {
  return QStringLiteral("%1-%2")
      .arg(QCoreApplication::applicationPid())
      .arg(QRandomGenerator::global()->generate(), 8, 16, QLatin1Char('0'));
}

// The case file of the unsaved state, and where the user's own case file is.
std::string autosaveText(const Case& shown, const std::string& path, const QString& caseFile) {
  nlohmann::json document = nlohmann::json::parse(CaseFile::toJson(shown, path));
  document[CaseAutosave::kRecordKey] = {{"caseFile", caseFile.toStdString()}};
  return document.dump(2) + "\n";
}

}  // namespace

CaseAutosave::CaseAutosave(QUndoStack* history, ShownCase shownCase, QObject* parent)
    : QObject(parent),
      history_(history),
      shownCase_(std::move(shownCase)),
      sessionId_(newSessionId()) {
  timer_.setSingleShot(true);
  timer_.setInterval(kDefaultDelayMs);
  connect(&timer_, &QTimer::timeout, this, &CaseAutosave::writeNow);
  connect(history_, &QUndoStack::indexChanged, this, &CaseAutosave::onIndexChanged);
  connect(history_, &QUndoStack::cleanChanged, this, &CaseAutosave::onCleanChanged);
}

CaseAutosave::~CaseAutosave() {
  remove();
  lock_.removeFile();
}

QString CaseAutosave::folder() {
  const QString data = QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation);
  return data.isEmpty() ? QString() : data + QStringLiteral("/autosave");
}

void CaseAutosave::caseOpened() {
  remove();
  if (const Case* shown = shownCase_()) openedState_ = shown->visualState;
}

// Every change restarts the delay, so a drag is written once, after it ends.
void CaseAutosave::onIndexChanged() {
  if (!history_->isClean()) timer_.start();
}

void CaseAutosave::onCleanChanged(bool clean) {
  if (!clean) {
    timer_.start();
    return;
  }
  // Saved, or undone back to the saved state: nothing is at risk, and this is the state to
  // return to.
  remove();
  if (const Case* shown = shownCase_()) openedState_ = shown->visualState;
}

void CaseAutosave::writeNow() {
  timer_.stop();
  const Case* shown = shownCase_();
  if (shown == nullptr || history_->isClean()) {
    remove();
    return;
  }
  write(*shown);
}

void CaseAutosave::write(const Case& shown) {
  if (!prepareFolder()) {
    emit failed(tr("No folder for autosaves at %1").arg(folder()));
    return;
  }
  if (!lock_.isHeld()) lock_ = AutosaveLock(filePath(kLockSuffix));
  if (!lock_.isHeld()) {
    emit failed(tr("Cannot lock %1").arg(filePath(kLockSuffix)));
    return;
  }
  Case opened = shown;
  opened.visualState = openedState_;
  try {
    CaseFile::write(opened, openedPath().toStdString());
    AtomicFileWriter::write(path().toStdString(),
                            autosaveText(shown, path().toStdString(), caseFile_));
  } catch (const LoadError& error) {
    emit failed(DiagnosticText::describe(error.diagnostic()));
    return;
  }
  emit written(path());
}

void CaseAutosave::remove() {
  timer_.stop();
  for (const QString& file : {path(), openedPath()}) {
    QFile::remove(file);
    AtomicFileWriter::removeOrphanedTemporaries(file.toStdString());
  }
}

QString CaseAutosave::path() const { return filePath(kAutosaveSuffix); }

QString CaseAutosave::openedPath() const { return filePath(kOpenedSuffix); }

QString CaseAutosave::filePath(const char* suffix) const {
  return (folder_.isEmpty() ? folder() : folder_) + QLatin1Char('/') + sessionId_ +
         QLatin1String(suffix);
}

// The canonical path, so that the relative source paths of the case files resolve through the
// same folders they were computed from even when the data folder is reached by a symbolic link.
bool CaseAutosave::prepareFolder() {
  if (!folder_.isEmpty()) return true;
  const QString wanted = folder();
  if (wanted.isEmpty() || !QDir().mkpath(wanted)) return false;
  folder_ = QDir(wanted).canonicalPath();
  return !folder_.isEmpty();
}

}  // namespace diaphane::ui
