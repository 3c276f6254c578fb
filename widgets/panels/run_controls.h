#pragma once
/// \file
/// The run controls: live or trajectory mode, play/pause, step back and forward by one Delta t,
/// reset, the timeline slider, and the plan of Sec. 2.3 (T, N, alpha, integrator). They show
/// the document's state and emit requests.
///
/// The plan fields accept what the scenario format accepts (scenario.h) and never clamp: an
/// entry outside that range is framed red and named in a red line under the controls, and the
/// plan in effect stays. A valid edit takes effect at once and, in trajectory mode, re-plans
/// 300 ms later (one run for a burst of edits); until then the Plan button says the run on
/// screen is stale. Outside trajectory mode the timeline and the plan fields do nothing and are
/// disabled; Plan stays, as the way from live mode to a planned run.
///
/// The controls sit in one row when the window is wide enough and fold the plan fields into
/// a second row when it is not (presentation mode's large text on a projector), so they never
/// force the window wider than the screen.
///
/// While a long plan runs on the document's worker thread, a row under the controls shows its
/// progress (read from the document ten times a second, not per step) and a Cancel button.

#include <QWidget>

#include "document/scene_document.h"

#include <QTimer>

class QBoxLayout;
class QComboBox;
class QLabel;
class QProgressBar;
class QPushButton;
class QSlider;
class QToolButton;

namespace redlab::gui {

class NumberField;

class RunControls : public QWidget {
  Q_OBJECT

 public:
  explicit RunControls(const SceneDocument& document, QWidget* parent = nullptr);

  QToolButton* playButton() const { return play_; }
  /// The Live, Trajectory or Rates button (in the tab order; Space presses it).
  QToolButton* modeButton(RunMode mode) const;
  QPushButton* planButton() const { return plan_; }
  QSlider* timeline() const { return timeline_; }
  NumberField* periodField() const { return period_; }
  NumberField* intervalsField() const { return intervals_; }
  NumberField* decelerationField() const { return deceleration_; }
  QComboBox* integratorBox() const { return integrator_; }
  /// Steps planned of the plan in flight; shown only while planning.
  QProgressBar* planProgress() const { return progress_; }
  /// Stops the plan in flight; shown only while planning.
  QPushButton* cancelPlanButton() const { return cancel_; }
  /// How often the progress bar reads the document's step counter.
  static constexpr int kProgressIntervalMs = 100;
  /// Delay between a valid plan edit and the re-plan it starts in trajectory mode.
  static constexpr int kReplanDelayMs = 300;
  /// True while the run on screen was planned with other T, N, alpha or integrator than the
  /// fields show (between an edit and its re-plan, or after a re-plan that failed).
  bool planIsStale() const;
  /// True when an edit should re-plan after the pause: trajectory mode, a stale plan and an N
  /// small enough to plan in a moment (kMaxAutoReplanIntervals).
  bool replansByItself() const;
  /// Shows the answer to a plan request: empty clears the red line, else it says why.
  void showResult(const QString& problem);
  /// The red line under the controls (empty when hidden).
  QString message() const;
  /// True while the plan fields are folded into a second row.
  bool twoRows() const;

  /// As narrow as the wider of the two rows: the controls fold rather than hold the window.
  QSize minimumSizeHint() const override;

 signals:
  void modeRequested(redlab::gui::RunMode mode);
  void runningRequested(bool running);
  void stepRequested(int delta);  ///< Samples (trajectory) or frames (live, +1 only)
  void resetRequested();
  void planRequested();
  void cancelPlanningRequested();  ///< The Cancel beside the planning progress bar
  void planParametersRequested(double period, int intervals, double deceleration,
                               redlab::Integrator integrator);
  void cursorRequested(int sample);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  void changeEvent(QEvent* event) override;

 private:
  /// One row if the width allows both groups side by side, else two.
  void arrangeRows();
  void refresh();
  /// Checks the button of the document's mode, and only it.
  void showMode();
  void refreshTimeline();
  void refreshStaleness();
  /// Requests the plan with `field`'s new value (the others as in effect).
  void emitPlan(NumberField* field, double value);
  void emitIntegrator();
  void showRefusal(const QString& message);
  /// Shows or hides the progress row with the document's planning().
  void refreshPlanning();
  void refreshProgress();

  const SceneDocument& document_;
  bool refreshing_{false};
  /// The plan the run on screen was made with (meaningful while there is one).
  TrajectoryPlan planOfRun_{};
  QTimer replan_;
  NumberField* lastEdited_{nullptr};
  QBoxLayout* outer_{nullptr};
  QBoxLayout* rows_{nullptr};
  QWidget* transport_{nullptr};   ///< Modes, play buttons, timeline, time
  QWidget* planFields_{nullptr};  ///< T, N, alpha, integrator, Plan
  QToolButton* live_{nullptr};
  QToolButton* trajectory_{nullptr};
  QToolButton* rates_{nullptr};
  QToolButton* reset_{nullptr};
  QToolButton* back_{nullptr};
  QToolButton* play_{nullptr};
  QToolButton* forward_{nullptr};
  QSlider* timeline_{nullptr};
  QLabel* time_{nullptr};
  NumberField* period_{nullptr};
  NumberField* intervals_{nullptr};
  NumberField* deceleration_{nullptr};
  QComboBox* integrator_{nullptr};
  QPushButton* plan_{nullptr};
  QLabel* message_{nullptr};       ///< Why an entry was refused, in red under the controls.
  QWidget* planningRow_{nullptr};  ///< The progress bar and Cancel, while planning.
  QProgressBar* progress_{nullptr};
  QPushButton* cancel_{nullptr};
  QTimer progressTimer_;
};

}  // namespace redlab::gui
