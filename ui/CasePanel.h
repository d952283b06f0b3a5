#pragma once
// The case panel: series metadata and the list of segments with their triangle counts.
#include <QWidget>

namespace diaphane {
class Case;
}

class QTreeWidget;
class QLineEdit;
class QLabel;

namespace diaphane::ui {

class CasePanel : public QWidget {
  Q_OBJECT
 public:
  explicit CasePanel(QWidget* parent = nullptr);
  void setCase(const Case* shownCase);

 private:
  void fillMetadata(const Case& shownCase);
  void fillSegments(const Case& shownCase);
  void applyFilter(const QString& text);

  QTreeWidget* metadata_ = nullptr;
  QLineEdit* filter_ = nullptr;
  QTreeWidget* segments_ = nullptr;
};

}  // namespace diaphane::ui
