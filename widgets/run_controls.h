#pragma once
/// \file
/// The run controls: live or trajectory mode, play/pause, step back and forward by one Delta t,
/// reset, the timeline slider, and the plan of Sec. 2.3 (T, N, alpha, integrator). They show
/// the document's state and emit requests.
///
/// The controls sit in one row when the window is wide enough and fold the plan fields into
/// a second row when it is not (presentation mode's large text on a projector), so they never
/// force the window wider than the screen.

#include <QWidget>

#include "scene_document.h"

class QBoxLayout;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QSpinBox;
class QToolButton;

namespace redlab::gui {

class RunControls : public QWidget {
  Q_OBJECT

 public:
  explicit RunControls(const SceneDocument& document, QWidget* parent = nullptr);

  QToolButton* playButton() const { return play_; }
  QPushButton* planButton() const { return plan_; }
  QSlider* timeline() const { return timeline_; }
  QSpinBox* intervalsField() const { return intervals_; }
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
  void refreshTimeline();
  void emitPlan();

  const SceneDocument& document_;
  bool refreshing_{false};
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
  QDoubleSpinBox* period_{nullptr};
  QSpinBox* intervals_{nullptr};
  QDoubleSpinBox* deceleration_{nullptr};
  QComboBox* integrator_{nullptr};
  QPushButton* plan_{nullptr};
};

}  // namespace redlab::gui
