#pragma once
/// \file
/// The self-motion explorer: with the end-effector held fixed, a slider moves the arm along its
/// self-motion manifold (traceSelfMotion); a plot shows the chosen cost along it, and where
/// gradient projection (Eq. 2.21) would settle. The slider asks the document for postures.
///
/// The trace always belongs to the scene on screen: it is traced again whenever the panel is
/// shown, the scene changes, or someone else moves the arm, and a posture is only asked for
/// when it puts the end-effector within kTipTolerance of where it is (else the panel traces
/// again instead). One drag of the slider is one undo step: it reports its start and end as
/// dragStarted() and dragFinished(), as the canvas does.

#include <QWidget>

#include <vector>

#include <Eigen/Core>

#include "redlab/kinematics/self_motion.h"

class QComboBox;
class QCustomPlot;
class QCPGraph;
class QLabel;
class QPushButton;
class QSlider;

namespace redlab::gui {

class SceneDocument;

class SelfMotionPanel : public QWidget {
  Q_OBJECT

 public:
  /// What is plotted along the manifold.
  enum class Measure { JointRange, Manipulability, Clearance };

  /// The most a posture the slider asks for may move the end-effector (m).
  static constexpr double kTipTolerance = 1e-6;

  explicit SelfMotionPanel(const SceneDocument& document, QWidget* parent = nullptr);

  QSlider* slider() const { return slider_; }
  QComboBox* measureBox() const { return measure_; }
  const SelfMotionPath& path() const { return path_; }
  /// The end-effector position the trace holds (m).
  const Eigen::Vector2d& tracedTip() const { return tip_; }
  /// Index of the sample where gradient projection would settle from the traced posture.
  int settlingSample() const { return settle_; }
  /// Traces the manifold again from the document's posture.
  void retrace();

 signals:
  void postureRequested(const Eigen::VectorXd& q);
  /// The slider was pressed: the postures until dragFinished() are one edit for undo.
  void dragStarted();
  void dragFinished();

 protected:
  void showEvent(QShowEvent* event) override;

 private:
  void showSample(int sample);
  void updateCurve();
  double measureAt(const Eigen::VectorXd& q) const;
  /// Whether posture q of the trace keeps the end-effector of the scene on screen in place.
  bool keepsTheTip(const Eigen::VectorXd& q) const;

  const SceneDocument& document_;
  SelfMotionPath path_;
  std::vector<double> values_;
  int settle_{0};
  Eigen::VectorXd requested_;  ///< The last posture this panel asked for.
  Eigen::Vector2d tip_{Eigen::Vector2d::Zero()};
  QComboBox* measure_{nullptr};
  QSlider* slider_{nullptr};
  QLabel* readout_{nullptr};
  QCustomPlot* plot_{nullptr};
  QCPGraph* curve_{nullptr};
  QCPGraph* current_{nullptr};
  QCPGraph* settled_{nullptr};
  QPushButton* settleButton_{nullptr};
};

}  // namespace redlab::gui
