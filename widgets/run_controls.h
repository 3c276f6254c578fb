#pragma once
/// \file
/// The run controls: live or trajectory mode, play/pause, step back and forward by one Delta t,
/// reset, the timeline slider, and the plan of Sec. 2.3 (T, N, alpha, integrator). They show
/// the document's state and emit requests.

#include <QWidget>

#include "scene_document.h"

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

 signals:
  void modeRequested(redlab::gui::RunMode mode);
  void runningRequested(bool running);
  void stepRequested(int delta);  ///< Samples (trajectory) or frames (live, +1 only)
  void resetRequested();
  void planRequested();
  void planParametersRequested(double period, int intervals, double deceleration,
                               redlab::Integrator integrator);
  void cursorRequested(int sample);

 private:
  void refresh();
  void refreshTimeline();
  void emitPlan();

  const SceneDocument& document_;
  bool refreshing_{false};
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
