#include "ui/VisualStateCommand.h"

#include <utility>

namespace diaphane::ui {

VisualStateCommand::VisualStateCommand(const QString& text, VisualState before, VisualState after,
                                       Apply apply, int editId, int editSerial)
    : QUndoCommand(text),
      before_(std::move(before)),
      after_(std::move(after)),
      apply_(std::move(apply)),
      editId_(editId),
      editSerial_(editSerial) {}

void VisualStateCommand::undo() { apply_(before_); }

void VisualStateCommand::redo() { apply_(after_); }

bool VisualStateCommand::mergeWith(const QUndoCommand* other) {
  const auto* next = dynamic_cast<const VisualStateCommand*>(other);
  if (next == nullptr || next->editId_ != editId_ || next->editSerial_ != editSerial_) return false;
  after_ = next->after_;
  setObsolete(after_ == before_);  // dragged back to where it started: no history entry
  return true;
}

}  // namespace diaphane::ui
