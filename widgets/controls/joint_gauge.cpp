#include "controls/joint_gauge.h"

#include <cmath>

#include <QPainter>
#include <QRectF>

#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"

namespace redlab::gui {

JointGauge::JointGauge(const ArmModel& model, const Eigen::VectorXd& q, int joint,
                       const ViewTransform& view)
    : type_(model.joints[joint].type),
      origin_(framePoints(model, q).col(joint)),
      baseAngle_(joint == 0 ? 0.0 : linkAngle(model, q, joint - 1)),
      length_(model.joints[joint].length),
      view_(view) {}

QPointF JointGauge::point(double value) const {
  if (type_ == JointType::Revolute) {
    const double angle = baseAngle_ + value;
    // Pixels have y down: a positive world angle turns counter-clockwise on screen.
    return centre() + QPointF(kArcRadius * std::cos(angle), -kArcRadius * std::sin(angle));
  }
  const Eigen::Vector2d along(std::cos(baseAngle_), std::sin(baseAngle_));
  const QPointF onSlide = view_.toPixels(origin_ + (length_ + value) * along);
  // Right-hand normal of the slide, in pixels (y down): the bar sits below a slide along +x,
  // away from the links that rise from it.
  const QPointF normal(along.y(), along.x());
  return onSlide + kBarOffset * normal;
}

double JointGauge::valueAt(const QPointF& pixel, double near) const {
  const Eigen::Vector2d world = view_.toWorld(pixel) - origin_;
  if (type_ == JointType::Prismatic) {
    const Eigen::Vector2d along(std::cos(baseAngle_), std::sin(baseAngle_));
    return world.dot(along) - length_;
  }
  double value = std::atan2(world.y(), world.x()) - baseAngle_;
  value += 2.0 * kPi * std::round((near - value) / (2.0 * kPi));
  return value;
}

void JointGauge::drawSpan(QPainter& painter, double from, double to) const {
  if (type_ != JointType::Revolute) {
    painter.drawLine(point(from), point(to));
    return;
  }
  const QRectF circle(centre() - QPointF(kArcRadius, kArcRadius),
                      QSizeF(2 * kArcRadius, 2 * kArcRadius));
  // QPainter measures arcs in sixteenths of a degree, counter-clockwise as the joint angles.
  constexpr double kSixteenthDegrees = 16.0 * 180.0 / kPi;
  painter.drawArc(circle, static_cast<int>(std::lround((baseAngle_ + from) * kSixteenthDegrees)),
                  static_cast<int>(std::lround((to - from) * kSixteenthDegrees)));
}

}  // namespace redlab::gui
