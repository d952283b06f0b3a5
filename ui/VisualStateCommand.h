#pragma once
// One undoable change of the visual state: the state before and after, applied through a
// callback that also refreshes the views. Consecutive commands of the same continuous edit (one
// slider drag, one spin box being typed into) merge into one history entry, and an entry whose
// edit returned to its starting value is dropped.
#include <QUndoCommand>
#include <functional>

#include "model/VisualState.h"

namespace diaphane::ui {

class VisualStateCommand : public QUndoCommand {
 public:
  using Apply = std::function<void(const VisualState&)>;

  // `editId` >= 0 names a kind of continuous edit (e.g. the window level); `editSerial` tells one
  // drag of it from the next. -1 never merges.
  VisualStateCommand(const QString& text, VisualState before, VisualState after, Apply apply,
                     int editId = -1, int editSerial = 0);

  void undo() override;
  void redo() override;
  [[nodiscard]] int id() const override { return editId_; }
  bool mergeWith(const QUndoCommand* other) override;

 private:
  VisualState before_;
  VisualState after_;
  Apply apply_;
  int editId_;
  int editSerial_;
};

}  // namespace diaphane::ui
