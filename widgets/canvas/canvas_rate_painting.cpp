// The layers of CanvasPainter that draw velocities: the joint rates, a null-space direction of
// J_e as joint arrows, the manipulability ellipse and, in rates mode, the x-dot arrow. The
// ellipse and the null-space direction come from the core's analyzeJacobian(), computed once
// per paint for both.
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <vector>

#include "canvas/canvas_painter.h"
#include "canvas/label_placement.h"
#include "document/scene_document.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"

namespace redlab::gui {

const JacobianAnalysis& CanvasPainter::positionJacobian() {
  if (!jacobian_)
    jacobian_ = analyzeJacobian(
        endEffectorJacobian(document_.model(), document_.posture(), TaskSpace::Position));
  return *jacobian_;
}

void CanvasPainter::drawJointRates() {
  const LiveStepResult& step = document_.lastStep();
  Eigen::VectorXd rates;
  if (document_.mode() == RunMode::Trajectory && document_.trajectory())
    rates = document_.trajectory()->history.jointRates().col(document_.cursor());
  else
    rates = step.jointRates;
  drawJointArrows(rates, style::kPurple, "dq%1/dt = %2 %3", 30.0);
}

void CanvasPainter::drawJointArrows(const Eigen::VectorXd& rates, const QColor& colour,
                                    const char* labelFormat, double radius) {
  const ArmModel& model = document_.model();
  if (rates.size() != model.dof() || !rates.allFinite())
    return;
  const Eigen::VectorXd& q = document_.posture();
  const Eigen::Matrix2Xd points = framePoints(model, q);
  LabelPlacer& labels = labelPlacer();
  // The arrows first, each kept clear of the labels: a label placed later must not hide one.
  struct Pending {
    QPointF joint;
    QString text;
    double preferred;
  };
  std::vector<Pending> pending;
  for (int i = 0; i < model.dof(); ++i) {
    const double rate = rates[i];
    if (std::abs(rate) < 1e-4)
      continue;
    const QPointF joint = view_.toPixels(points.col(i));
    const double base = i == 0 ? 0.0 : linkAngle(model, q, i - 1);
    const QString unit = model.joints[i].type == JointType::Revolute ? "rad/s" : "m/s";
    const QString label = QString(labelFormat).arg(i + 1).arg(rate, 0, 'f', 4).arg(unit);
    // The label goes on the joint's free side: between its links, where the widest angle is.
    std::vector<QPointF> links;
    links.push_back(i == 0 ? QPointF(0, 1) : view_.toPixels(points.col(i - 1)) - joint);
    links.push_back(view_.toPixels(points.col(i + 1)) - joint);
    if (model.joints[i].type == JointType::Revolute) {
      // An arc around the joint, from the link's direction, sweeping 0.5 rad per rad/s.
      const double start = linkAngle(model, q, i);
      const double sweep = std::clamp(0.5 * rate, -2.5, 2.5);
      QPainterPath arc;
      const int segments = 24;
      QPointF last, beforeLast;
      for (int s = 0; s <= segments; ++s) {
        const double a = start + sweep * s / segments;
        const QPointF point = joint + QPointF(radius * std::cos(a), -radius * std::sin(a));
        if (s == 0)
          arc.moveTo(point);
        else
          arc.lineTo(point);
        beforeLast = last;
        last = point;
      }
      p_.setBrush(Qt::NoBrush);
      p_.setPen(QPen(colour, 3.0, Qt::SolidLine, Qt::RoundCap));
      p_.drawPath(arc);
      drawArrow(beforeLast, last, colour, 3.0);
      labels.avoidDisc(joint, radius + 4.0);
    } else {
      const Eigen::Vector2d along(std::cos(base), std::sin(base));
      const QPointF from = view_.toPixels(points.col(i + 1));
      const QPointF to =
          from + QPointF(along.x(), -along.y()) * std::clamp(40.0 * rate, -80.0, 80.0);
      drawArrow(from, to, colour, 3.0);
      labels.avoidSegment(from, to, 6.0);
      links.push_back(to - joint);
    }
    pending.push_back({joint, label, freeSideAngle(links)});
  }
  const QFontMetricsF metrics(p_.font());
  for (const Pending& entry : pending) {
    const QSizeF size(metrics.horizontalAdvance(entry.text) + 6, metrics.height() + 4);
    const QRectF box = labels.place(entry.joint, size, entry.preferred, 6.0);
    placedLabels_.push_back(box);
    drawLabelIn(box, entry.text, colour.darker(160));
  }
}

void CanvasPainter::drawManipulability() {
  // The velocity ellipse {J_e q-dot : |q-dot| = 1}: semi-axes sigma_i along u_i (Eq. 2.16),
  // drawn kRateArrowScale metres per m/s like the x-dot arrow. It flattens at a singularity.
  const JacobianAnalysis& analysis = positionJacobian();
  if (analysis.singularValues.size() < 2)
    return;  // a one-joint arm: no ellipse, a segment
  const Eigen::Vector2d sigma = analysis.singularValues.head<2>();
  const Eigen::Matrix2d u = analysis.u;
  const Eigen::Vector2d centre = document_.endEffector().head<2>();
  QPainterPath ellipse;
  const int segments = 72;
  for (int s = 0; s <= segments; ++s) {
    const double a = 2.0 * kPi * s / segments;
    const Eigen::Vector2d point =
        centre + ArmCanvas::kRateArrowScale *
                     (sigma[0] * std::cos(a) * u.col(0) + sigma[1] * std::sin(a) * u.col(1));
    if (s == 0)
      ellipse.moveTo(view_.toPixels(point));
    else
      ellipse.lineTo(view_.toPixels(point));
  }
  QColor fill = style::kGreen;
  fill.setAlpha(35);
  p_.setBrush(fill);
  p_.setPen(QPen(style::kGreen.darker(120), 2.0, Qt::DashLine));
  p_.drawPath(ellipse);
  drawLabel(
      view_.toPixels(centre + ArmCanvas::kRateArrowScale * sigma[0] * u.col(0)) + QPointF(6, -6),
      QString("σ = %1, %2").arg(sigma[0], 0, 'f', 3).arg(sigma[1], 0, 'f', 3),
      style::kGreen.darker(170));
}

void CanvasPainter::drawNullSpace() {
  // One unit null-space direction of J_e (the last right singular vector): the joint motion
  // that leaves the end-effector where it is, the self-motion of Sec. 2.2.1.
  const JacobianAnalysis& analysis = positionJacobian();
  if (analysis.v.cols() <= analysis.u.cols())
    return;  // no more joints than task coordinates: no self-motion
  Eigen::VectorXd direction = analysis.v.col(analysis.v.cols() - 1);
  // A consistent sign from frame to frame: the largest entry positive.
  Eigen::Index largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  if (direction[largest] < 0.0)
    direction = -direction;
  drawJointArrows(direction, style::kGreen, "n%1 = %2 %3", 44.0);
}

void CanvasPainter::drawTaskRate(bool hovered) {
  const Eigen::Vector2d tip = document_.endEffector().head<2>();
  const Eigen::Vector2d rate = document_.taskRate().head<2>();
  const QPointF from = view_.toPixels(tip);
  const QPointF to = view_.toPixels(tip + ArmCanvas::kRateArrowScale * rate);
  drawArrow(from, to, style::kBlack, 4.0);
  // What the method achieved, J_e q-dot, dashed over the demand: they differ when the method
  // trades accuracy for bounded rates (damped least squares, configuration control).
  const Resolution& resolution = document_.lastStep().rates.resolution;
  if (document_.lastStep().ok() && resolution.taskError.size() >= 2) {
    const Eigen::Vector2d achieved = rate + resolution.taskError.head<2>();
    const QPointF reached = view_.toPixels(tip + ArmCanvas::kRateArrowScale * achieved);
    p_.setPen(QPen(style::kGreen, 3.0, Qt::DashLine, Qt::RoundCap));
    p_.drawLine(from, reached);
  }
  p_.setPen(QPen(style::kBlack, 2.0));
  p_.setBrush(hovered ? style::kOrange : QColor(255, 255, 255));
  p_.drawEllipse(to, hovered ? 9.0 : 7.0, hovered ? 9.0 : 7.0);
  // Its value up and right of the tip, or wherever it covers neither the arm nor the legend.
  const QString label =
      QString("ẋ = (%1, %2) m/s").arg(rate.x(), 0, 'f', 3).arg(rate.y(), 0, 'f', 3);
  const QFontMetricsF metrics(p_.font());
  const QSizeF size(metrics.horizontalAdvance(label) + 6, metrics.height() + 4);
  drawLabelIn(labelPlacer().place(to, size, -0.25 * kPi, 8.0), label, style::kBlack);
}

}  // namespace redlab::gui
