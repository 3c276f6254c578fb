#include "panels/self_motion_panel.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

#include <qcustomplot.h>

#include "canvas/canvas_style.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/costs.h"
#include "redlab/methods/tasks/obstacle_task.h"

namespace redlab::gui {
namespace {

// Steps each way and their length (joint-space arc length, rad or m).
constexpr int kStepsEachWay = 120;
constexpr double kStep = 0.02;
// The joint-range cost for a joint without both limits: a range so wide it adds nothing.
constexpr double kUnlimitedRange = 1e3;

}  // namespace

SelfMotionPanel::SelfMotionPanel(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  auto* layout = new QVBoxLayout(this);
  auto* hint = new QLabel(
      "The end-effector stays where it is; the slider moves the arm along its self-motion "
      "(the null space of J_e, Sec. 2.2.1). The plot shows the chosen measure along the way "
      "and ◆ where gradient projection (Eq. 2.21) would take the arm from the traced posture.");
  hint->setWordWrap(true);
  layout->addWidget(hint);
  measure_ = new QComboBox;
  measure_->addItem("Joint-range cost Φ (Eq. 2.88): min", static_cast<int>(Measure::JointRange));
  measure_->addItem("Manipulability w: max", static_cast<int>(Measure::Manipulability));
  measure_->addItem("Clearance to obstacles (m): max", static_cast<int>(Measure::Clearance));
  layout->addWidget(measure_);
  slider_ = new QSlider(Qt::Horizontal);
  slider_->setToolTip("Self-motion: joint-space arc length s from the traced posture");
  layout->addWidget(slider_);
  readout_ = new QLabel;
  readout_->setWordWrap(true);
  layout->addWidget(readout_);
  plot_ = new QCustomPlot;
  // The side panel runs beside the canvas under the run controls: a taller minimum than this
  // makes the window, in presentation fonts, taller than a 600-line screen can take full screen.
  plot_->setMinimumHeight(150);
  plot_->xAxis->setLabel("s (joint-space arc length)");
  curve_ = plot_->addGraph();
  curve_->setPen(QPen(style::kBlue, 2.5));
  current_ = plot_->addGraph();
  current_->setLineStyle(QCPGraph::lsNone);
  current_->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssCircle, style::kVermillion, style::kVermillion, 10));
  settled_ = plot_->addGraph();
  settled_->setLineStyle(QCPGraph::lsNone);
  settled_->setScatterStyle(
      QCPScatterStyle(QCPScatterStyle::ssDiamond, style::kGreen, style::kGreen, 12));
  layout->addWidget(plot_, 1);
  auto* buttons = new QHBoxLayout;
  auto* trace = new QPushButton("Trace from here");
  trace->setToolTip("Trace the manifold again through the posture on screen");
  settleButton_ = new QPushButton("Go to ◆");
  settleButton_->setToolTip("Move to where gradient projection (Eq. 2.21) would settle");
  buttons->addWidget(trace);
  buttons->addWidget(settleButton_);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  connect(slider_, &QSlider::valueChanged, this, &SelfMotionPanel::showSample);
  connect(slider_, &QSlider::sliderPressed, this, &SelfMotionPanel::dragStarted);
  connect(slider_, &QSlider::sliderReleased, this, &SelfMotionPanel::dragFinished);
  connect(measure_, qOverload<int>(&QComboBox::activated), this, [this] { updateCurve(); });
  connect(trace, &QPushButton::clicked, this, &SelfMotionPanel::retrace);
  connect(settleButton_, &QPushButton::clicked, this, [this] { slider_->setValue(settle_); });
  // A new scene, or a posture set by someone else, starts a new trace; while the panel is
  // hidden, showing it does (showEvent).
  connect(&document_, &SceneDocument::sceneChanged, this, [this] {
    if (isVisible())
      retrace();
  });
  connect(&document_, &SceneDocument::frameChanged, this, [this] {
    if (isVisible() && requested_.size() == document_.posture().size() &&
        (requested_ - document_.posture()).norm() > 1e-6 && !document_.running())
      retrace();
  });
  retrace();
}

void SelfMotionPanel::showEvent(QShowEvent* event) {
  QWidget::showEvent(event);
  retrace();  // whatever happened while the panel was hidden, it shows the scene on screen
}

bool SelfMotionPanel::keepsTheTip(const Eigen::VectorXd& q) const {
  const ArmModel& model = document_.model();
  if (q.size() != model.dof() || document_.posture().size() != model.dof())
    return false;
  const Eigen::Vector2d tip = forwardKinematics(model, q, TaskSpace::Position).head<2>();
  return (tip - document_.endEffector().head<2>()).norm() <= kTipTolerance &&
         (tip - tip_).norm() <= kTipTolerance;
}

double SelfMotionPanel::measureAt(const Eigen::VectorXd& q) const {
  const ArmModel& model = document_.model();
  switch (static_cast<Measure>(measure_->currentData().toInt())) {
    case Measure::JointRange: {
      JointRangeWeights weights;
      weights.centre = Eigen::VectorXd::Zero(model.dof());
      weights.range = Eigen::VectorXd::Constant(model.dof(), kUnlimitedRange);
      bool limited = false;
      for (int i = 0; i < model.dof(); ++i)
        if (const auto& limits = model.joints[i].limits; limits && limits->twoSided()) {
          weights.centre[i] = limits->centre();
          weights.range[i] = limits->range();
          limited = true;
        }
      // Without a joint limited on both sides the cost says nothing: plot nothing.
      return limited ? PNormJointRangeCost(weights, 6.0).value(q)
                     : std::numeric_limits<double>::quiet_NaN();
    }
    case Measure::Manipulability:
      return manipulability(model, TaskSpace::Position, q);
    case Measure::Clearance:
      return obstacleClearance(model, q, document_.obstacles());
  }
  return 0.0;
}

void SelfMotionPanel::retrace() {
  const ArmModel& model = document_.model();
  try {
    path_ = traceSelfMotion(model, TaskSpace::Position, document_.posture(), kStepsEachWay, kStep);
  } catch (const std::exception& error) {
    path_ = SelfMotionPath{};
    values_.clear();
    // Nothing of an earlier trace stays on the plot.
    for (QCPGraph* graph : {curve_, current_, settled_})
      graph->data()->clear();
    plot_->replot(QCustomPlot::rpQueuedReplot);
    readout_->setText(QString("No self-motion here: %1").arg(error.what()));
    slider_->setEnabled(false);
    settleButton_->setEnabled(false);
    return;
  }
  slider_->setEnabled(true);
  settleButton_->setEnabled(true);
  requested_ = document_.posture();
  tip_ = document_.endEffector().head<2>();
  const QSignalBlocker block(slider_);
  slider_->setRange(0, path_.size() - 1);
  slider_->setValue(path_.origin);
  updateCurve();
}

void SelfMotionPanel::updateCurve() {
  const bool maximize =
      static_cast<Measure>(measure_->currentData().toInt()) != Measure::JointRange;
  values_.clear();
  QVector<double> s, v;
  for (int k = 0; k < path_.size(); ++k) {
    const double value = measureAt(path_.postures.col(k));
    values_.push_back(value);
    if (std::isfinite(value)) {
      s << path_.arcLength[k];
      v << value;
    }
  }
  curve_->setData(s, v);
  settle_ = settlingIndex(values_, path_.origin, maximize);
  plot_->yAxis->setLabel(measure_->currentText().section(':', 0, 0));
  if (settle_ >= 0 && settle_ < path_.size() && std::isfinite(values_[settle_]))
    settled_->setData({path_.arcLength[settle_]}, {values_[settle_]});
  else
    settled_->data()->clear();
  plot_->rescaleAxes();
  showSample(slider_->value());
}

void SelfMotionPanel::showSample(int sample) {
  if (sample < 0 || sample >= path_.size())
    return;
  const Eigen::VectorXd q = path_.postures.col(sample);
  if (sample < static_cast<int>(values_.size()) && std::isfinite(values_[sample]))
    current_->setData({path_.arcLength[sample]}, {values_[sample]});
  else
    current_->data()->clear();  // no marker left over from an earlier trace
  QStringList joints;
  for (int i = 0; i < q.size(); ++i)
    joints << QString::number(q[i], 'f', 4);
  const double value = sample < static_cast<int>(values_.size()) ? values_[sample] : std::nan("");
  readout_->setText(
      QString("s = %1, q = (%2), value %3%4")
          .arg(path_.arcLength[sample], 0, 'f', 3)
          .arg(joints.join(", "))
          .arg(std::isfinite(value) ? QString::number(value, 'g', 5)
                                    : QString("– (no joint limited on both sides, "
                                              "or no obstacle)"))
          .arg(path_.message.empty()
                   ? QString()
                   : QString("\nThe path ends: %1").arg(QString::fromStdString(path_.message))));
  plot_->replot(QCustomPlot::rpQueuedReplot);
  if (sample != path_.origin || requested_.size() != q.size() || (requested_ - q).norm() > 0.0) {
    // A trace of another arm, or of a posture the arm has left, would move the end-effector:
    // trace again from the scene on screen instead.
    if (!keepsTheTip(q)) {
      retrace();
      return;
    }
    requested_ = q;
    emit postureRequested(q);
  }
}

}  // namespace redlab::gui
