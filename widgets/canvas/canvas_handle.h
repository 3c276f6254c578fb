#pragma once
/// \file
/// What the canvas can grab: the interface of a draggable handle, the name a handle goes by,
/// and the requests a drag sends. The handles themselves are in canvas_handles.h.
///
/// A handle knows its hit shape (a distance in pixels), what a drag does to the scene and its
/// line on the status bar. Like Qt's graphics-view items it computes nothing of the scene: it
/// reads the document and sends requests, which the document validates and applies.

#include <QPointF>
#include <QString>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/motion/trajectory_path.h"

namespace redlab::gui {

class SceneDocument;
class ViewTransform;

/// Rates mode draws x-dot as an arrow this many metres long per m/s; its tip is a handle.
inline constexpr double kRateArrowScale = 0.5;

/// Which handle: what the painter highlights and tests point at.
struct CanvasHandle {
  enum class Kind {
    None,
    Target,
    ObstacleBody,
    ObstacleRadius,
    LimitLower,
    LimitUpper,
    BufferLower,
    BufferUpper,
    Link,          ///< Pose mode: the link after joint `index`
    TaskRate,      ///< Rates mode: the tip of the x-dot arrow at the end-effector
    PathVertex,    ///< Trajectory mode: polyline point `index` (0-based, after x_1)
    CircleCentre,  ///< Trajectory mode: the circle path's centre
    CircleRadius,  ///< Trajectory mode: the circle's point opposite x_1
    LinkLength,    ///< Arm editing: the far end of link `index`
  };
  Kind kind{Kind::None};
  int index{-1};  ///< Obstacle or joint index (0-based)
  bool operator==(const CanvasHandle& other) const {
    return kind == other.kind && index == other.index;
  }
  bool isObstacle() const { return kind == Kind::ObstacleBody || kind == Kind::ObstacleRadius; }
};

/// Where a handle sends what a drag asks for. The names are the document's request methods;
/// the canvas forwards each as a signal that MainWindow wires to the document.
class CanvasRequests {
 public:
  virtual ~CanvasRequests() = default;
  virtual void setTarget(const Eigen::Vector2d& position) = 0;
  virtual void setTaskRate(const Eigen::Vector2d& velocity) = 0;
  virtual void moveObstacle(int index, const Eigen::Vector2d& centre) = 0;
  virtual void setObstacleRadius(int index, double radius) = 0;
  virtual void setObstacleVelocity(int index, const Eigen::Vector2d& velocity) = 0;
  virtual void setJointLimits(int joint, const JointLimits& limits) = 0;
  /// Pose mode: one joint's value (the document clamps it to the joint's limits).
  virtual void setJointValue(int joint, double value) = 0;
  /// Pose mode: the live step keeps `joint` still while its link is in hand, until
  /// releaseJoint().
  virtual void holdJoint(int joint) = 0;
  virtual void releaseJoint() = 0;
  /// Trajectory mode: the scene's path (a vertex or the circle dragged).
  virtual void setPath(const TrajectoryPath& path) = 0;
  /// Arm editing: the fixed length l_i of one link (0-based).
  virtual void setLinkLength(int joint, double length) = 0;
};

/// What a handle reads: the scene and the map from metres to pixels. Both must outlive it.
struct HandleContext {
  const SceneDocument& document;
  const ViewTransform& view;
};

/// Something on the canvas that a press can grab and a drag can move.
///
/// A gesture is press(), any number of dragTo() and release(); dragTo() is also called with the
/// release position just before release(). Handles read the scene afresh at every call, so a
/// handle stays right while the document changes under the drag.
class DragHandle {
 public:
  /// How close (pixels) a press must be to grab most handles.
  static constexpr double kGrabRadius = 12.0;

  explicit DragHandle(const HandleContext& context) : context_(context) {}
  virtual ~DragHandle() = default;
  DragHandle(const DragHandle&) = delete;
  DragHandle& operator=(const DragHandle&) = delete;

  /// The handle's name.
  virtual CanvasHandle id() const = 0;
  /// Distance in pixels from `pixel` to the hit shape (0 on or inside it, infinite when the
  /// handle is not on screen).
  virtual double distance(const QPointF& pixel) const = 0;
  /// A press at most this many pixels away grabs the handle.
  virtual double reach() const { return kGrabRadius; }
  bool reaches(const QPointF& pixel) const { return distance(pixel) <= reach(); }
  /// Handles that crowd one another (the squares and circles on the joints' small gauges) share
  /// a cluster; a press that reaches several handles of one cluster grabs the nearest of them
  /// (see pickHandle). kNoCluster: the order of the handle list alone decides.
  virtual int cluster() const { return kNoCluster; }
  static constexpr int kNoCluster = 0;

  /// The left button went down on the handle at `pixel`.
  virtual void press(const QPointF& /*pixel*/, CanvasRequests& /*requests*/) {}
  /// The mouse moved to `pixel` with the handle in hand.
  virtual void dragTo(const QPointF& pixel, CanvasRequests& requests) = 0;
  /// The button came up (after the last dragTo()).
  virtual void release(CanvasRequests& /*requests*/) {}

  /// True when the wheel over the handle edits it (instead of zooming the view).
  virtual bool takesWheel() const { return false; }
  /// The wheel turned `notches` notches over the handle (called only if takesWheel()).
  virtual void turnWheel(double /*notches*/, CanvasRequests& /*requests*/) {}

  /// The handle's part of the status line, read while hovering and while dragging, so it
  /// shows the dragged value ("  |  target x^d = (...) m: drag it").
  virtual QString describe() const = 0;

 protected:
  const SceneDocument& document() const { return context_.document; }
  const ViewTransform& view() const { return context_.view; }

 private:
  HandleContext context_;
};

}  // namespace redlab::gui
