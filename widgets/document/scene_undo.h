#pragma once
/// \file
/// Undo and redo of scene edits. SceneUndo watches a SceneDocument: every edited() becomes one
/// QUndoCommand named after the edit, holding the scene before and after it; undo and redo
/// bring those back with SceneDocument::restore(), which records nothing. The edits of one
/// canvas drag (between beginDrag() and endDrag()) merge into one command, so a drag is one
/// undo step.

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "document/scene_document.h"

namespace redlab::gui {

class SceneUndo : public QObject {
  Q_OBJECT

 public:
  /// Records the edits of `document`, which must outlive this object.
  explicit SceneUndo(SceneDocument& document, QObject* parent = nullptr);

  QUndoStack& stack() { return stack_; }
  const QUndoStack& stack() const { return stack_; }

  /// Edits until endDrag() merge into one undo step (ArmCanvas::dragStarted).
  void beginDrag();
  /// Ends the current drag's step (ArmCanvas::dragFinished).
  void endDrag();

 signals:
  /// An undo or redo could not bring its scene back; `problem` says why.
  void restoreFailed(const QString& problem);

 private:
  /// Records the edit the document just made, named `undoText`.
  void record(const QString& undoText);
  /// Brings back `snapshot` without recording it.
  void restore(const SceneSnapshot& snapshot);

  SceneDocument& document_;
  QUndoStack stack_;
  bool restoring_{false};
  bool dragging_{false};
  /// Serial number of the current drag; commands of the same drag merge.
  int drag_{0};
};

}  // namespace redlab::gui
