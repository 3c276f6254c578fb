#pragma once
/// \file
/// The self-motion explorer: with the end-effector held fixed, a slider moves the arm along its
/// self-motion manifold (traceSelfMotion); a plot shows the chosen cost along it, and where
/// gradient projection (Eq. 2.21) would settle. The slider asks the document for postures.

#include <QWidget>

#include <vector>

#include <Eigen/Core>

#include "redlab/self_motion.h"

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

  explicit SelfMotionPanel(const SceneDocument& document, QWidget* parent = nullptr);

  QSlider* slider() const { return slider_; }
  QComboBox* measureBox() const { return measure_; }
  const SelfMotionPath& path() const { return path_; }
  /// Index of the sample where gradient projection would settle from the traced posture.
  int settlingSample() const { return settle_; }
  /// Traces the manifold again from the document's posture.
  void retrace();

 signals:
  void postureRequested(const Eigen::VectorXd& q);

 private:
  void showSample(int sample);
  void updateCurve();
  double measureAt(const Eigen::VectorXd& q) const;

  const SceneDocument& document_;
  SelfMotionPath path_;
  std::vector<double> values_;
  int settle_{0};
  Eigen::VectorXd requested_;  ///< The last posture this panel asked for.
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
