#include "ui/RecoverableAutosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/CaseFile.h"
#include "model/Diagnostics.h"
#include "model/LoadError.h"
#include "ui/CaseAutosave.h"
#include "ui/DiagnosticText.h"
#include "util/AtomicFileWriter.h"

namespace diaphane::ui {
namespace {

QString sessionOf(const QString& fileName, const char* suffix) {
  return fileName.chopped(static_cast<qsizetype>(std::char_traits<char>::length(suffix)));
}

QString inFolder(const QString& folder, const QString& sessionId, const char* suffix) {
  return folder + QLatin1Char('/') + sessionId + QLatin1String(suffix);
}

// Sessions that died before their first autosave was complete, or after removing it: their lock
// and whatever part was written go.
void removeLeftovers(const QDir& folder) {
  const QString lockPattern = QStringLiteral("*") + QLatin1String(CaseAutosave::kLockSuffix);
  for (const QString& name : folder.entryList({lockPattern}, QDir::Files)) {
    const QString sessionId = sessionOf(name, CaseAutosave::kLockSuffix);
    const QString autosave = inFolder(folder.path(), sessionId, CaseAutosave::kAutosaveSuffix);
    if (QFile::exists(autosave)) continue;
    AutosaveLock lock(folder.filePath(name));
    if (!lock.isHeld()) continue;
    const QString opened = inFolder(folder.path(), sessionId, CaseAutosave::kOpenedSuffix);
    QFile::remove(opened);
    for (const QString& file : {autosave, opened})
      AtomicFileWriter::removeOrphanedTemporaries(file.toStdString());
    lock.removeFile();
  }
}

// A name in `folder` that no file has yet, so that nothing set aside before is replaced.
QString unusedName(const QString& folder, const QString& fileName) {
  QString candidate = folder + QLatin1Char('/') + fileName;
  for (int number = 2; QFile::exists(candidate); ++number) {
    candidate = folder + QLatin1Char('/') + fileName + QLatin1Char('.') + QString::number(number);
  }
  return candidate;
}

QString recordedCaseFile(const QString& path) {
  try {
    std::ifstream stream(path.toStdString(), std::ios::binary);
    const nlohmann::json document = nlohmann::json::parse(stream);
    const nlohmann::json record =
        document.value(CaseAutosave::kRecordKey, nlohmann::json::object());
    return QString::fromStdString(record.value("caseFile", std::string()));
  } catch (const nlohmann::json::exception&) {
    return {};  // readManifest has read the file; a bad record only loses where to save
  }
}

}  // namespace

std::vector<RecoverableAutosave> RecoverableAutosave::findAll(const QString& folder) {
  std::vector<RecoverableAutosave> found;
  const QDir dir(folder);
  if (folder.isEmpty() || !dir.exists()) return found;
  const QString pattern = QStringLiteral("*") + QLatin1String(CaseAutosave::kAutosaveSuffix);
  for (const QString& name : dir.entryList({pattern}, QDir::Files, QDir::Time)) {
    if (name.endsWith(QLatin1String(CaseAutosave::kOpenedSuffix))) continue;
    const QString sessionId = sessionOf(name, CaseAutosave::kAutosaveSuffix);
    AutosaveLock lock(inFolder(folder, sessionId, CaseAutosave::kLockSuffix));
    if (!lock.isHeld()) continue;  // its session is running
    RecoverableAutosave autosave(folder, sessionId, std::move(lock));
    autosave.read();
    found.push_back(std::move(autosave));
  }
  removeLeftovers(dir);
  return found;
}

RecoverableAutosave::RecoverableAutosave(const QString& folder, const QString& sessionId,
                                         AutosaveLock lock)
    : folder_(folder),
      sessionId_(sessionId),
      path_(inFolder(folder, sessionId, CaseAutosave::kAutosaveSuffix)),
      lock_(std::move(lock)) {}

void RecoverableAutosave::read() {
  lastModified_ = QFileInfo(path_).lastModified();
  try {
    Diagnostics ignored;
    caseName_ = QString::fromStdString(CaseFile::readManifest(path_.toStdString(), ignored).name);
  } catch (const LoadError& error) {
    problem_ = DiagnosticText::describe(error.diagnostic());
    return;
  }
  caseFile_ = recordedCaseFile(path_);
}

std::optional<VisualState> RecoverableAutosave::openedState(std::size_t segmentCount) const {
  try {
    Diagnostics ignored;
    const Case opened = CaseFile::readManifest(openedPath().toStdString(), ignored);
    if (opened.segments.size() != segmentCount) return std::nullopt;
    return opened.visualState;
  } catch (const LoadError&) {
    return std::nullopt;
  }
}

void RecoverableAutosave::discard() {
  for (const QString& file : {path_, openedPath()}) {
    QFile::remove(file);
    AtomicFileWriter::removeOrphanedTemporaries(file.toStdString());
  }
  lock_.removeFile();
}

QString RecoverableAutosave::setAside() {
  const QString damaged = folder_ + QStringLiteral("/damaged");
  QDir().mkpath(damaged);
  for (const QString& file : {path_, openedPath()}) {
    QFile::rename(file, unusedName(damaged, QFileInfo(file).fileName()));
    AtomicFileWriter::removeOrphanedTemporaries(file.toStdString());
  }
  lock_.removeFile();
  return damaged;
}

QString RecoverableAutosave::openedPath() const {
  return inFolder(folder_, sessionId_, CaseAutosave::kOpenedSuffix);
}

}  // namespace diaphane::ui
