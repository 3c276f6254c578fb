#include "document/scene_undo.h"

#include <QUndoCommand>

#include <functional>
#include <utility>

namespace redlab::gui {
namespace {

/// One scene edit (or one whole drag): the scene before and after it, named by the edit.
class SceneEditCommand : public QUndoCommand {
 public:
  /// Commands of the same drag share this id; QUndoStack only offers those to mergeWith().
  static constexpr int kDragId = 0x5ced;

  SceneEditCommand(const QString& text, SceneSnapshot before, SceneSnapshot after, int drag,
                   std::function<void(const SceneSnapshot&)> restore)
      : before_(std::move(before)),
        after_(std::move(after)),
        drag_(drag),
        restore_(std::move(restore)) {
    setText(text);
  }

  void undo() override { restore_(before_); }
  void redo() override {
    // QUndoStack::push() calls redo(); the document has already made this edit.
    if (applied_) {
      applied_ = false;
      return;
    }
    restore_(after_);
  }
  int id() const override { return drag_ > 0 ? kDragId : -1; }
  bool mergeWith(const QUndoCommand* other) override {
    const auto* next = static_cast<const SceneEditCommand*>(other);
    if (next->drag_ != drag_)
      return false;
    after_ = next->after_;
    // A drag that ends where it began changes nothing: the stack drops the command.
    setObsolete(sameSnapshot(before_, after_));
    return true;
  }

 private:
  SceneSnapshot before_;
  SceneSnapshot after_;
  int drag_{0};  ///< 0: not part of a drag.
  bool applied_{true};
  std::function<void(const SceneSnapshot&)> restore_;
};

}  // namespace

SceneUndo::SceneUndo(SceneDocument& document, QObject* parent)
    : QObject(parent), document_(document) {
  connect(&document_, &SceneDocument::edited, this, &SceneUndo::record);
}

void SceneUndo::beginDrag() {
  dragging_ = true;
  ++drag_;
}

void SceneUndo::endDrag() {
  dragging_ = false;
}

void SceneUndo::record(const QString& undoText) {
  if (restoring_)
    return;
  const SceneSnapshot& before = document_.beforeLastEdit();
  const SceneSnapshot& after = document_.snapshot();
  const int drag = dragging_ ? drag_ : 0;
  // Outside a drag an edit that changes nothing (a field re-entered) is not worth a step;
  // inside one it may still merge into a step that does change something.
  if (drag == 0 && sameSnapshot(before, after))
    return;
  stack_.push(new SceneEditCommand(undoText, before, after, drag,
                                   [this](const SceneSnapshot& s) { restore(s); }));
}

void SceneUndo::restore(const SceneSnapshot& snapshot) {
  restoring_ = true;
  const QString problem = document_.restore(snapshot);
  restoring_ = false;
  if (!problem.isEmpty())
    emit restoreFailed(problem);
}

}  // namespace redlab::gui
