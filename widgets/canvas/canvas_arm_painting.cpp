// The layers of CanvasPainter that draw arms: the scene's arm, its joints' limit gauges, the
// compare variants' ghosts and a circle run's posture after each cycle.
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <vector>

#include "canvas/canvas_painter.h"
#include "canvas/joint_size.h"
#include "controls/joint_gauge.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"

namespace redlab::gui {
namespace {

// The colour a `t` of the way from `a` to `b` (t clamped to [0, 1]).
QColor blendColour(const QColor& a, const QColor& b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  return QColor::fromRgbF(a.redF() + t * (b.redF() - a.redF()),
                          a.greenF() + t * (b.greenF() - a.greenF()),
                          a.blueF() + t * (b.blueF() - a.blueF()));
}

}  // namespace

void CanvasPainter::drawLimitGauges(const CanvasHandle& hovered) {
  const ArmModel& model = document_.model();
  const Eigen::VectorXd& q = document_.posture();
  const Eigen::VectorXd weights = document_.jointLimitWeights();
  const double w0 = std::max(1e-12, document_.taskWeight(SceneTask::JointLimits));
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.joints[i].limits;
    if (!limits)
      continue;
    const JointGauge gauge(model, q, i, view_);
    // Infinite sides are drawn a little way out, so a one-sided range still shows.
    const double span = model.joints[i].type == JointType::Revolute ? kPi : 0.5;
    const double lower = std::isfinite(limits->lower) ? limits->lower : q[i] - span;
    const double upper = std::isfinite(limits->upper) ? limits->upper : q[i] + span;
    const double tau = limits->buffer;
    // A revolute gauge is a true arc (one stroke, not a polyline: 20 joints' gauges must stay
    // well inside a frame), a prismatic one a straight bar.
    const auto stroke = [&](double from, double to) { gauge.drawSpan(p_, from, to); };
    // A joint past one of its limits shows its whole range in red until it is back inside.
    const bool outside = q[i] < limits->lower || q[i] > limits->upper;
    p_.setBrush(Qt::NoBrush);
    p_.setPen(QPen(outside ? style::kVermillion : style::kGreen, 3.0, Qt::SolidLine, Qt::FlatCap));
    stroke(lower, upper);
    // Buffer zones (Eq. 2.74), coloured by the joint's current weight w_i / W_0.
    const QColor zone = blendColour(style::kBuffer, style::kVermillion, weights[i] / w0);
    p_.setPen(QPen(zone, 9.0, Qt::SolidLine, Qt::FlatCap));
    if (std::isfinite(limits->lower))
      stroke(lower, std::min(upper, lower + tau));
    if (std::isfinite(limits->upper))
      stroke(std::max(lower, upper - tau), upper);
    // Current value.
    p_.setPen(QPen(outside ? style::kVermillion : style::kBlack, 2.0));
    p_.setBrush(outside ? style::kVermillion : style::kBlack);
    p_.drawEllipse(gauge.point(q[i]), 3.5, 3.5);
    // Handles: limits as squares, buffer edges as circles.
    const auto handle = [&](CanvasHandle::Kind kind, double value, bool square) {
      const bool isHovered = hovered.kind == kind && hovered.index == i;
      const double r = sizes_.handle * (isHovered ? 1.4 : 1.0);
      const QPointF c = gauge.point(value);
      p_.setPen(QPen(style::kBlack, 1.5));
      p_.setBrush(isHovered ? style::kOrange : QColor(255, 255, 255));
      if (square)
        p_.drawRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
      else
        p_.drawEllipse(c, r, r);
    };
    // Buffer circles first, limit squares on top: where they overlap (a narrow buffer) the
    // square is what a press grabs (pickHandle), so it is also what shows.
    if (std::isfinite(limits->lower))
      handle(CanvasHandle::Kind::BufferLower, lower + tau, false);
    if (std::isfinite(limits->upper))
      handle(CanvasHandle::Kind::BufferUpper, upper - tau, false);
    if (std::isfinite(limits->lower))
      handle(CanvasHandle::Kind::LimitLower, lower, true);
    if (std::isfinite(limits->upper))
      handle(CanvasHandle::Kind::LimitUpper, upper, true);
  }
}

void CanvasPainter::drawArm() {
  const ArmModel& model = document_.model();
  const Eigen::VectorXd& q = document_.posture();
  const Eigen::Matrix2Xd points = framePoints(model, q);
  const CollisionReport& report = document_.collisions();
  std::vector<bool> touching(model.dof(), false);
  for (const LinkObstacleContact& pair : report.pairs)
    if (pair.overlapping && pair.link >= 0 && pair.link < model.dof())
      touching[pair.link] = true;

  // Base: a hatched ground block under the origin.
  const QPointF base = view_.toPixels(points.col(0));
  p_.setPen(QPen(style::kBlack, 2.0));
  p_.setBrush(QBrush(QColor(120, 120, 120), Qt::BDiagPattern));
  p_.drawRect(QRectF(base.x() - 22, base.y() + 6, 44, 14));
  p_.drawLine(QPointF(base.x() - 26, base.y() + 6), QPointF(base.x() + 26, base.y() + 6));

  // Links: at least `link` pixels wide, or their true 2 cm thickness when zoomed in.
  const double width = std::max(sizes_.link, view_.toPixels(SceneDocument::kLinkThickness));
  for (int i = 0; i < model.dof(); ++i) {
    const QPointF a = view_.toPixels(points.col(i));
    const QPointF b = view_.toPixels(points.col(i + 1));
    const QColor colour = touching[i] ? style::kVermillion : style::kBlue;
    if (model.joints[i].type == JointType::Prismatic) {
      // A prismatic link: a hollow rail (the sleeve) with the sliding rod inside.
      p_.setPen(QPen(colour, width + 6, Qt::SolidLine, Qt::FlatCap));
      p_.drawLine(a, b);
      p_.setPen(QPen(QColor(255, 255, 255), width, Qt::SolidLine, Qt::FlatCap));
      p_.drawLine(a, b);
      p_.setPen(QPen(colour, 3.0, Qt::SolidLine, Qt::FlatCap));
      p_.drawLine(a, b);
    } else {
      p_.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap));
      p_.drawLine(a, b);
    }
  }
  // Joints: circles for revolute, squares (slider blocks) for prismatic; smaller where the
  // links on screen are short (joint_size.h).
  const double r = jointRadius(sizes_.joint, model, q, view_);
  for (int i = 0; i < model.dof(); ++i) {
    const QPointF c = view_.toPixels(points.col(i));
    p_.setPen(QPen(style::kBlack, 2.5));
    p_.setBrush(QColor(255, 255, 255));
    if (model.joints[i].type == JointType::Prismatic) {
      p_.drawRect(QRectF(c.x() - 1.2 * r, c.y() - 1.2 * r, 2.4 * r, 2.4 * r));
      p_.drawLine(c + QPointF(-0.6 * r, 0), c + QPointF(0.6 * r, 0));
    } else {
      p_.drawEllipse(c, r, r);
    }
  }
  // End-effector: a filled dot with a ring.
  const QPointF tip = view_.toPixels(points.col(model.dof()));
  p_.setPen(QPen(style::kBlack, 2.5));
  p_.setBrush(style::kBlack);
  p_.drawEllipse(tip, 0.6 * r, 0.6 * r);
  p_.setBrush(Qt::NoBrush);
  p_.drawEllipse(tip, 1.3 * r, 1.3 * r);
}

void CanvasPainter::drawCycleGhosts(const std::vector<Eigen::VectorXd>& postures) {
  // Faint: the lesson is in how far apart they are, not in the arms themselves.
  const ArmModel& model = document_.model();
  p_.setBrush(Qt::NoBrush);
  p_.setPen(QPen(QColor(120, 120, 120, 110), 0.4 * sizes_.link, Qt::SolidLine, Qt::RoundCap,
                 Qt::RoundJoin));
  for (const Eigen::VectorXd& q : postures) {
    if (q.size() != model.dof() || !q.allFinite())
      continue;
    const Eigen::Matrix2Xd points = framePoints(model, q);
    QPolygonF arm;
    for (int k = 0; k < points.cols(); ++k)
      arm << view_.toPixels(points.col(k));
    p_.drawPolyline(arm);
  }
}

void CanvasPainter::drawGhosts() {
  const ArmModel& model = document_.model();
  int index = 0;
  for (const GhostArm& ghost : document_.ghosts()) {
    const QColor colour = style::ghostColour(index);
    const Qt::PenStyle line = style::ghostLine(index);
    ++index;
    if (ghost.posture.size() != model.dof() || !ghost.posture.allFinite())
      continue;
    const Eigen::Matrix2Xd points = framePoints(model, ghost.posture);
    QPainterPath path;
    path.moveTo(view_.toPixels(points.col(0)));
    for (int k = 1; k < points.cols(); ++k)
      path.lineTo(view_.toPixels(points.col(k)));
    p_.setBrush(Qt::NoBrush);
    p_.setPen(QPen(colour, 0.6 * sizes_.link, line, Qt::RoundCap, Qt::RoundJoin));
    p_.drawPath(path);
    p_.setPen(QPen(colour.darker(130), 2.0));
    p_.setBrush(QColor(255, 255, 255));
    for (int k = 1; k < points.cols() - 1; ++k)
      p_.drawEllipse(view_.toPixels(points.col(k)), 4.0, 4.0);
    const QPointF tip = view_.toPixels(points.col(points.cols() - 1));
    p_.setBrush(colour);
    p_.drawEllipse(tip, 5.0, 5.0);
    drawLabel(tip + QPointF(10, 16 + 16 * index), QString::fromStdString(ghost.label),
              colour.darker(150));
  }
}

}  // namespace redlab::gui
