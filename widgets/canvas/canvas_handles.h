#pragma once
/// \file
/// The canvas's handles, one small class per kind, the list of them a scene has, and the one
/// rule that picks the handle a press grabs.

#include <QElapsedTimer>

#include <memory>
#include <optional>
#include <utility>
#include <vector>

#include "canvas/canvas_handle.h"
#include "canvas/canvas_style.h"

namespace redlab {
struct Obstacle;
}

namespace redlab::gui {

using HandleList = std::vector<std::unique_ptr<DragHandle>>;

/// Every handle of the scene as it stands, in the order a press prefers them: while the arm is
/// edited the links' far ends, in trajectory mode the path's points (or the circle's centre and
/// far point), the target (or in rates mode the x-dot arrow), each joint's limit squares and
/// buffer circles, in pose mode the links from the tip down, then the obstacles from the last
/// added down (ring before body).
HandleList buildCanvasHandles(const HandleContext& context, bool poseMode, bool armEditing = false);

/// The handle a press at `pixel` grabs, taken out of `handles`: the first one in reach, unless it
/// belongs to a cluster (DragHandle::cluster(), the joint gauges' handles): then the nearest of
/// that cluster's handles in reach, the earlier one on a tie. A gauge handle's hit shape is the
/// square or circle drawn for it (distance 0 on it), and squares come before circles, so a press
/// on a limit square grabs the limit even with its buffer circle a pixel away (Example 2.7).
/// Returns null when none is in reach. Every pick (press, hover, wheel, menu) goes through here.
std::unique_ptr<DragHandle> pickHandle(HandleList handles, const QPointF& pixel);

/// World position of the tip of rates mode's x-dot arrow (kRateArrowScale metres per m/s).
Eigen::Vector2d taskRateTip(const SceneDocument& document);

/// The target x^d: a drag moves it, keeping the grab point under the mouse.
class TargetHandle final : public DragHandle {
 public:
  using DragHandle::DragHandle;
  CanvasHandle id() const override { return {CanvasHandle::Kind::Target, -1}; }
  double distance(const QPointF& pixel) const override;
  /// A little wider than the others: the target is what students grab first.
  double reach() const override { return kGrabRadius + 4.0; }
  void press(const QPointF& pixel, CanvasRequests& requests) override;
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  QString describe() const override;

 private:
  Eigen::Vector2d grabOffset_{Eigen::Vector2d::Zero()};
};

/// Rates mode: the tip of the x-dot arrow at the end-effector; a drag sets x-dot.
class TaskRateHandle final : public DragHandle {
 public:
  using DragHandle::DragHandle;
  CanvasHandle id() const override { return {CanvasHandle::Kind::TaskRate, -1}; }
  double distance(const QPointF& pixel) const override;
  double reach() const override { return kGrabRadius + 4.0; }
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  QString describe() const override;
};

/// What the body and the ring of one obstacle share: its status line and the wheel (radius).
class ObstacleHandle : public DragHandle {
 public:
  /// Smallest radius a drag or the wheel can give an obstacle (m): its body (the radius less
  /// the link thickness) must stay a disc.
  static constexpr double kMinRadius = 0.03;
  /// The wheel scales the radius by this per notch.
  static constexpr double kRadiusStep = 1.06;

  ObstacleHandle(const HandleContext& context, int index) : DragHandle(context), index_(index) {}
  bool takesWheel() const override { return true; }
  void turnWheel(double notches, CanvasRequests& requests) override;
  QString describe() const override;

 protected:
  int index() const { return index_; }
  /// Null when the obstacle is gone (removed under the drag).
  const Obstacle* obstacle() const;
  /// Pixels from `pixel` to the obstacle's centre, and its radius in pixels.
  std::pair<double, double> distanceAndRing(const QPointF& pixel) const;
  /// What a drag of this part does, for the end of the status line.
  virtual QString gestureHint() const = 0;

 private:
  int index_;
};

/// The inside of an obstacle's surface of influence: a drag moves the obstacle, and a flick
/// on release throws it (it then moves in live mode).
class ObstacleBodyHandle final : public ObstacleHandle {
 public:
  using ObstacleHandle::ObstacleHandle;
  CanvasHandle id() const override { return {CanvasHandle::Kind::ObstacleBody, index()}; }
  /// 0 inside the disc.
  double distance(const QPointF& pixel) const override;
  double reach() const override { return 0.0; }
  void press(const QPointF& pixel, CanvasRequests& requests) override;
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  void release(CanvasRequests& requests) override;

 private:
  QString gestureHint() const override { return "  (drag: move; wheel: radius)"; }

  Eigen::Vector2d grabOffset_{Eigen::Vector2d::Zero()};
  // Recent (milliseconds, centre) samples of the drag, to throw the obstacle on release.
  QElapsedTimer clock_;
  std::vector<std::pair<qint64, Eigen::Vector2d>> trail_;
};

/// The circle of an obstacle's surface of influence: a drag sets its radius r_o.
class ObstacleRingHandle final : public ObstacleHandle {
 public:
  using ObstacleHandle::ObstacleHandle;
  CanvasHandle id() const override { return {CanvasHandle::Kind::ObstacleRadius, index()}; }
  /// Pixels off the circle, inside or out.
  double distance(const QPointF& pixel) const override;
  double reach() const override { return 6.0; }
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;

 private:
  QString gestureHint() const override { return "  (drag: radius)"; }
};

/// A handle on a joint's gauge (joint_gauge.h) that edits the joint's limits.
///
/// A drag keeps the limits valid: q_min < q_max by at least kMinRange, and 0 <= tau <= half the
/// range when both limits are finite (so the buffer zones of Eq. 2.74 do not overlap). A handle
/// dragged past what is allowed stops there, and describe() says why until the drag ends.
class JointLimitHandle : public DragHandle {
 public:
  enum class Side { Lower, Upper };
  /// Narrowest range a drag leaves (rad or m). Core validation only needs q_min <= q_max, but
  /// the range cost (Eq. 2.85) divides by q_max - q_min; a hundredth keeps it open with margin
  /// through the scenario file's rounding and is narrower than any range in the book.
  static constexpr double kMinRange = 0.01;
  /// Half the side of a limit square and the radius of a buffer circle, as drawn (pixels).
  static constexpr double kShapeSize = style::Sizes{}.handle;

  JointLimitHandle(const HandleContext& context, int joint, Side side)
      : DragHandle(context), joint_(joint), side_(side) {}
  /// Pixels off the drawn square or circle (0 on it).
  double distance(const QPointF& pixel) const override;
  /// Reach counted from the shape's edge, so a press grabs within kGrabRadius of its centre.
  double reach() const override { return kGrabRadius - kShapeSize; }
  int cluster() const override { return kGaugeCluster; }
  void press(const QPointF& pixel, CanvasRequests& requests) override;
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  QString describe() const override;

 protected:
  static constexpr int kGaugeCluster = 1;

  int joint() const { return joint_; }
  Side side() const { return side_; }
  /// "rad" or "m".
  QString unit() const;
  /// The joint value the handle stands at.
  virtual double value(const JointLimits& limits) const = 0;
  /// Pixels from `pixel` to the handle's shape drawn centred at `centre` (0 on or inside it).
  virtual double shapeDistance(const QPointF& pixel, const QPointF& centre) const = 0;
  /// Moves the handle's edge of `limits` toward `value` as far as the limits stay valid, and
  /// returns why it stopped short (empty when it did not).
  virtual QString apply(double value, JointLimits& limits) const = 0;

 private:
  int joint_;
  Side side_;
  /// The buffer when the drag began: a limit drag narrows it only while the range needs it.
  std::optional<double> pressBuffer_;
  /// Why the last dragTo() stopped short of the mouse (empty: it did not).
  QString stopped_;
};

/// A square at q_min or q_max: a drag moves that limit, up to kMinRange from the other one; the
/// buffer narrows to half the range when the range gets that narrow.
class LimitSquareHandle final : public JointLimitHandle {
 public:
  using JointLimitHandle::JointLimitHandle;
  CanvasHandle id() const override;

 private:
  double value(const JointLimits& limits) const override;
  double shapeDistance(const QPointF& pixel, const QPointF& centre) const override;
  QString apply(double value, JointLimits& limits) const override;
};

/// A circle at the inner edge of a buffer zone (q_min + tau or q_max - tau): a drag sets tau,
/// from 0 (the circle on its limit) to half the range (on the middle).
class BufferCircleHandle final : public JointLimitHandle {
 public:
  using JointLimitHandle::JointLimitHandle;
  CanvasHandle id() const override;

 private:
  double value(const JointLimits& limits) const override;
  double shapeDistance(const QPointF& pixel, const QPointF& centre) const override;
  QString apply(double value, JointLimits& limits) const override;
};

/// Pose mode: the link after joint `link`; a drag turns (or slides) that joint so the link
/// points at the mouse, stopping at the joint's limits. While the link is in hand the live
/// loop holds the joint still (press to release), so only the drag moves it.
class LinkHandle final : public DragHandle {
 public:
  LinkHandle(const HandleContext& context, int link) : DragHandle(context), link_(link) {}
  CanvasHandle id() const override { return {CanvasHandle::Kind::Link, link_}; }
  /// Pixels to the link's segment.
  double distance(const QPointF& pixel) const override;
  void press(const QPointF& pixel, CanvasRequests& requests) override;
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  void release(CanvasRequests& requests) override;
  QString describe() const override;

 private:
  int link_;
};

}  // namespace redlab::gui
