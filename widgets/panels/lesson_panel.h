#pragma once
/// \file
/// The Lesson tab: the steps of the lesson of the scene that was opened, one at a time, with
/// "Step k of M", the title, the text, what to watch, Back and Next, and "Back to this step"
/// once the scene has left the step's state (a drag, another method, the cursor moved). An
/// exercise step shows its ExerciseBox, and until the student has tried it, the marks it asks
/// for keep q-dot (its answer) off the canvas and out of the matrices.
///
/// The panel holds which step is shown and the scenario the lesson came with; the scene stays
/// the document's. Opening a step emits its requests: the state (which the window hands to
/// SceneDocument::showLessonState(), not an edit, so no undo step), the view to bring to the
/// front and the marks (highlights, arm labels, q-dot hidden).

#include <QTimer>
#include <QWidget>

#include <vector>

#include "document/scene_document.h"
#include "redlab/scenario/lesson.h"

class QLabel;
class QPushButton;

namespace redlab::gui {

class ExerciseBox;

class LessonPanel : public QWidget {
  Q_OBJECT

 public:
  /// Follows `document`, which must outlive the panel.
  explicit LessonPanel(const SceneDocument& document, QWidget* parent = nullptr);

  /// Takes up the lesson of the scene the document has just opened and shows its first step;
  /// a scene without one closes the lesson. Returns whether there is a lesson. The panel
  /// does so itself (on the next turn of the event loop) when the document's scene becomes
  /// another one with a lesson; the window calls it once a scene is opened, and for a scene
  /// opened again (Reset to the example), which starts the lesson over.
  bool openLesson();
  bool hasLesson() const { return !steps().empty(); }
  /// 0-based; -1 without a lesson.
  int currentStep() const { return current_; }
  int stepCount() const { return static_cast<int>(steps().size()); }
  /// Shows step `index` (clamped) and applies its state.
  void showStep(int index);
  void next() { showStep(current_ + 1); }
  void back() { showStep(current_ - 1); }
  /// Applies the shown step's state again.
  void backToStep();
  /// Whether the scene shows the current step's state.
  bool showsStep() const;
  /// Whether the step shown is an exercise.
  bool showsExercise() const;
  /// The scenario the lesson came with (as it was opened).
  const Scenario& lessonScene() const { return scene_; }

  QLabel* counterLabel() const { return counter_; }
  QLabel* titleLabel() const { return title_; }
  QLabel* textLabel() const { return text_; }
  QLabel* watchLabel() const { return watch_; }
  QPushButton* backButton() const { return back_; }
  QPushButton* nextButton() const { return next_; }
  QPushButton* restoreButton() const { return restore_; }
  ExerciseBox* exerciseBox() const { return exercise_; }

 signals:
  /// The scene is to show `state` of the lesson of `scene` (SceneDocument::showLessonState).
  void stateRequested(const Scenario& scene, const LessonState& state);
  /// The run arrived later than the state: its cursor is to go to `time` (s).
  void timeRequested(double time);
  /// The view a step brings to the front (a plot tab, a side tab, the compare table), with
  /// the key of the matrix to show for LessonView::Matrices (may be empty).
  void viewRequested(LessonView view, const QString& matrix);
  /// What the canvas and the matrices mark: the step's highlights, the arm's labels (an
  /// exercise's drawing), q-dot hidden (an exercise not yet tried); `matrix` is the key of
  /// the step's matrix highlight, or empty.
  void marksChanged(const std::vector<LessonHighlight>& highlights, bool armLabels,
                    bool ratesHidden, const QString& matrix);
  /// Step `step` (0-based) of `count` is shown.
  void stepShown(int step, int count);
  /// A lesson was opened (true; after its first step was shown) or closed (false).
  void lessonChanged(bool hasLesson);

 private:
  const std::vector<LessonStep>& steps() const;
  void showText();
  void emitMarks();
  void sceneChanged();
  void closeLesson();
  void updateRestore();

  const SceneDocument& document_;
  Scenario scene_;
  int current_{-1};
  std::vector<bool> tried_;
  /// The time of the step whose run is still being planned, until it lands; else < 0.
  double pendingTime_{-1.0};
  QLabel* counter_{nullptr};
  QLabel* title_{nullptr};
  QLabel* text_{nullptr};
  QLabel* watch_{nullptr};
  QLabel* empty_{nullptr};
  QPushButton* back_{nullptr};
  QPushButton* next_{nullptr};
  QPushButton* restore_{nullptr};
  ExerciseBox* exercise_{nullptr};
  QWidget* body_{nullptr};
  QTimer restoreTimer_;
};

}  // namespace redlab::gui
