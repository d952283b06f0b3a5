#pragma once
// The recently opened inputs (QSettings "recentFiles"), newest first, at most eight. One entry
// is what one open loaded: a case file, a folder, or several files opened together.
#include <QObject>
#include <QStringList>

class QMenu;

namespace diaphane::ui {

class RecentFiles : public QObject {
  Q_OBJECT
 public:
  explicit RecentFiles(QObject* parent = nullptr);
  // Moves `paths` to the top of the list.
  void add(const QStringList& paths);
  [[nodiscard]] QList<QStringList> entries() const;
  // Fills `menu` with one action per entry (and a way to clear the list).
  void fillMenu(QMenu* menu);

 signals:
  void openRequested(const QStringList& paths);

 private:
  void store(const QList<QStringList>& entries);
};

}  // namespace diaphane::ui
