#pragma once
/// \file
/// Undo and redo of scene edits. SceneUndo watches a SceneDocument: every edited() becomes one
/// QUndoCommand that holds the scene before and after the edit, and undo/redo bring those back
/// with SceneDocument::restore(), which records nothing. The edits of one canvas drag (between
/// beginDrag() and endDrag()) merge into one command, so a drag is one undo step.

#include <QObject>
#include <QString>
#include <QUndoStack>

#include "scene_document.h"

namespace redlab::gui {

/// A short name for what changed from `before` to `after` ("Move obstacle", "Change method"),
/// for the Edit menu. Empty when nothing that an undo brings back differs.
QString describeEdit(const SceneSnapshot& before, const SceneSnapshot& after);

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
  /// Records the edit the document just made.
  void record();
  /// Brings back `snapshot` without recording it.
  void restore(const SceneSnapshot& snapshot);
  /// Keeps the parts of the last known scene that change without an edit (the live posture,
  /// a mode switch) current, so the next command's "before" is what the user saw.
  void followFrame();

  SceneDocument& document_;
  QUndoStack stack_;
  SceneSnapshot lastKnown_;
  bool restoring_{false};
  /// Set by sceneChanged() until the next edit: a load emits it (and a new posture) before
  /// edited(), so until then the frames may already show the new scene.
  bool sceneMayBeReplaced_{false};
  bool dragging_{false};
  /// Serial number of the current drag; commands of the same drag merge.
  int drag_{0};
};

}  // namespace redlab::gui
