#include "TestData.h"

#include <QDir>
#include <QFileInfo>

namespace diaphane::test {

QString sharedDataRoot() {
  QString root = qEnvironmentVariable("DIAPHANE_SHARED_DATA");
  if (root.isEmpty()) root = QStringLiteral(DIAPHANE_SOURCE_DIR "/../shared/data");
  const QFileInfo info(root);
  if (!info.isDir()) return {};
  return QDir(info.absoluteFilePath()).canonicalPath();
}

std::string sharedPath(const QString& relative) {
  const QString root = sharedDataRoot();
  if (root.isEmpty()) return {};
  return QDir(root).filePath(relative).toStdString();
}

std::string repoPath(const QString& relative) {
  return QDir(QStringLiteral(DIAPHANE_SOURCE_DIR)).filePath(relative).toStdString();
}

}  // namespace diaphane::test
