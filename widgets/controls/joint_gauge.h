#pragma once
/// \file
/// Where a joint's range and buffers are drawn on the canvas, shared by drawing and hit tests.
///
/// A revolute joint's gauge is an arc of fixed pixel radius around the joint, measured from the
/// direction of the previous link (the joint angle is relative to it). A prismatic joint's gauge
/// is a bar beside its slide: value v sits where the link would end, l_i + v along the slide.

#include <QPointF>

class QPainter;

#include <Eigen/Core>

#include "canvas/view_transform.h"
#include "redlab/kinematics/arm_model.h"

namespace redlab::gui {

class JointGauge {
 public:
  /// Arc radius and bar offset in pixels.
  static constexpr double kArcRadius = 46.0;
  static constexpr double kBarOffset = 20.0;

  JointGauge(const ArmModel& model, const Eigen::VectorXd& q, int joint, const ViewTransform& view);

  JointType type() const { return type_; }
  /// Pixel position of joint value `value` on the gauge.
  QPointF point(double value) const;
  /// The joint value a pixel stands for; for a revolute joint the angle is taken within pi of
  /// `near`, so a dragged handle does not jump by 2 pi.
  double valueAt(const QPointF& pixel, double near) const;
  /// Pixel centre of a revolute gauge (the joint).
  QPointF centre() const { return view_.toPixels(origin_); }
  /// Base direction (rad) the joint value is measured from, in world coordinates.
  double baseAngle() const { return baseAngle_; }
  /// Draws the gauge from joint value `from` to `to` with the painter's pen: an arc of
  /// kArcRadius for a revolute joint, a straight bar for a prismatic one.
  void drawSpan(QPainter& painter, double from, double to) const;

 private:
  JointType type_;
  Eigen::Vector2d origin_;
  double baseAngle_;
  double length_;
  ViewTransform view_;
};

}  // namespace redlab::gui
