#pragma once
/// \file
/// The exercise of a lesson step: the question, the data of the problem (the arm, the posture,
/// x-dot), what the exercise assumes where the problem leaves a value open, an answer field in
/// the app's number syntax (one line for a vector, several for a matrix with its rows separated
/// by ';'), Check, and the outcome of each component with its tolerance. A text that cannot be
/// read is said inline and stays in the field. The worked steps (the method's matrices, shown
/// as the Matrices tab shows them) open after a first try or on request.
///
/// The answer is the core's (redlab/lesson/exercise_check.h), computed from the scene as it was
/// opened; the box reads nothing of the session and changes nothing.

#include <QWidget>

#include "redlab/scenario/lesson.h"
#include "redlab/scenario/scenario.h"

class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QVBoxLayout;

namespace redlab::gui {

/// A lesson's text in the application's language (QLocale), English where it has none.
QString lessonText(const LocalizedText& text);

class ExerciseBox : public QWidget {
  Q_OBJECT

 public:
  explicit ExerciseBox(QWidget* parent = nullptr);

  /// Shows `exercise` of `scene`; `tried` when the student has checked an answer or asked for
  /// the worked steps before. The typed answer of another exercise is dropped.
  void showExercise(const Scenario& scene, const LessonExercise& exercise, bool tried);
  /// Whether the student has checked an answer or asked for the worked steps.
  bool tried() const { return tried_; }

  /// The field the answer is typed in (a line, or for a matrix several).
  QWidget* answerField() const;
  /// The typed answer.
  QString answerText() const;
  void setAnswerText(const QString& text);
  QPushButton* checkButton() const { return check_; }
  QPushButton* workedStepsButton() const { return showWorked_; }
  /// The outcome of the last check, or the problem with its input, as shown.
  QString feedbackText() const;
  /// Whether the last check found the answer right.
  bool answerRight() const { return right_; }
  /// Whether the worked steps are shown.
  bool workedStepsShown() const;
  /// The data of the problem as shown (arm, posture, x-dot).
  QString dataText() const;

  /// Checks the typed answer (the Check button).
  void check();
  /// Opens the worked steps (the button).
  void showWorkedSteps();

 signals:
  /// The student checked an answer or asked for the worked steps, for the first time on
  /// this exercise.
  void triedChanged(bool tried);

 private:
  void markTried();
  void buildWorkedSteps();

  Scenario scene_;
  LessonExercise exercise_;
  bool tried_{false};
  bool right_{false};
  bool matrixAnswer_{false};
  QLabel* question_{nullptr};
  QLabel* data_{nullptr};
  QLabel* reading_{nullptr};
  QLabel* fieldHint_{nullptr};
  QLineEdit* line_{nullptr};
  QPlainTextEdit* lines_{nullptr};
  QPushButton* check_{nullptr};
  QLabel* feedback_{nullptr};
  QPushButton* showWorked_{nullptr};
  QWidget* worked_{nullptr};
  QVBoxLayout* workedLayout_{nullptr};
};

}  // namespace redlab::gui
