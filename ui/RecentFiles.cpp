#include "ui/RecentFiles.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace diaphane::ui {
namespace {

constexpr int kMaximumEntries = 8;
const QString kKey = QStringLiteral("recentFiles");
// Paths cannot contain a newline on any platform we build for; it separates files of one entry.
const QChar kSeparator = QLatin1Char('\n');

QString label(const QStringList& paths) {
  const QString first = QFileInfo(paths.first()).fileName();
  if (paths.size() == 1) return first;
  return QObject::tr("%1 and %n more", nullptr, static_cast<int>(paths.size() - 1)).arg(first);
}

}  // namespace

RecentFiles::RecentFiles(QObject* parent) : QObject(parent) {}

QList<QStringList> RecentFiles::entries() const {
  QList<QStringList> result;
  for (const QString& entry : QSettings().value(kKey).toStringList()) {
    result.append(entry.split(kSeparator, Qt::SkipEmptyParts));
  }
  return result;
}

void RecentFiles::store(const QList<QStringList>& entries) {
  QStringList flat;
  for (const QStringList& entry : entries) flat.append(entry.join(kSeparator));
  QSettings().setValue(kKey, flat);
}

void RecentFiles::add(const QStringList& paths) {
  if (paths.isEmpty()) return;
  QStringList absolute;
  for (const QString& path : paths) absolute.append(QFileInfo(path).absoluteFilePath());
  QList<QStringList> list = entries();
  list.removeAll(absolute);
  list.prepend(absolute);
  while (list.size() > kMaximumEntries) list.removeLast();
  store(list);
}

void RecentFiles::fillMenu(QMenu* menu) {
  menu->clear();
  const QList<QStringList> list = entries();
  for (const QStringList& entry : list) {
    QAction* action =
        menu->addAction(label(entry), this, [this, entry] { emit openRequested(entry); });
    action->setToolTip(entry.join(QStringLiteral(", ")));
  }
  if (list.isEmpty()) {
    menu->addAction(tr("No recent files"))->setEnabled(false);
    return;
  }
  menu->addSeparator();
  menu->addAction(tr("Clear the list"), this, [this] { store({}); });
}

}  // namespace diaphane::ui
