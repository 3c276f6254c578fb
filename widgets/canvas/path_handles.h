#pragma once
/// \file
/// Handles that edit the shape of things rather than move the scene: the points of a polyline
/// path and the centre and size of a circle path (trajectory mode), and the length of a link
/// (while the arm is being edited). Like the other handles they send requests only.

#include "canvas/canvas_handle.h"

namespace redlab::gui {

/// A point of the scene's polyline path (0-based among the points after x_1): a drag moves it.
class PathVertexHandle final : public DragHandle {
 public:
  PathVertexHandle(const HandleContext& context, int index) : DragHandle(context), index_(index) {}
  CanvasHandle id() const override { return {CanvasHandle::Kind::PathVertex, index_}; }
  double distance(const QPointF& pixel) const override;
  void press(const QPointF& pixel, CanvasRequests& requests) override;
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  QString describe() const override;

 private:
  int index_;
  Eigen::Vector2d grabOffset_{Eigen::Vector2d::Zero()};
};

/// The centre c of the scene's circle path: a drag moves it; the circle still starts at x_1,
/// so its radius |x_1 - c| follows.
class CircleCentreHandle final : public DragHandle {
 public:
  using DragHandle::DragHandle;
  CanvasHandle id() const override { return {CanvasHandle::Kind::CircleCentre, -1}; }
  double distance(const QPointF& pixel) const override;
  void press(const QPointF& pixel, CanvasRequests& requests) override;
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  QString describe() const override;

 private:
  Eigen::Vector2d grabOffset_{Eigen::Vector2d::Zero()};
};

/// The circle's point opposite its start x_1, at c + (c - x_1): a drag takes that point along,
/// so the circle grows or shrinks (and turns) about x_1, the centre midway.
class CircleRadiusHandle final : public DragHandle {
 public:
  using DragHandle::DragHandle;
  CanvasHandle id() const override { return {CanvasHandle::Kind::CircleRadius, -1}; }
  double distance(const QPointF& pixel) const override;
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  QString describe() const override;
};

/// The far end of link `link` while the arm is edited: a drag along the link sets its fixed
/// length l_i (for a prismatic joint the rail before the slide q_i), never below 0.
class LinkLengthHandle final : public DragHandle {
 public:
  /// Half the side of the square drawn at the link's end (pixels).
  static constexpr double kShapeSize = 5.0;
  /// How far beyond the end-effector the last link's handle sits, along the link (pixels). On
  /// the tip itself it covered the target, which the arm reaches and a student presses there
  /// to drag: the press took the link's length instead, and the drag away shortened the link
  /// to 0. Past the target's reach (TargetHandle::reach()) and its drawn cross, both stay in
  /// reach, and the handle still reads as the link's end.
  static constexpr double kTipClearance = 30.0;

  /// Where the handle of `link` is drawn and grabbed (world): the link's far end, and for the
  /// last link kTipClearance pixels beyond it along the link.
  static Eigen::Vector2d position(const SceneDocument& document, const ViewTransform& view,
                                  int link);

  LinkLengthHandle(const HandleContext& context, int link) : DragHandle(context), link_(link) {}
  CanvasHandle id() const override { return {CanvasHandle::Kind::LinkLength, link_}; }
  double distance(const QPointF& pixel) const override;
  /// Tighter than most: the end of a link is also where the next joint's gauge is centred.
  double reach() const override { return 8.0; }
  void dragTo(const QPointF& pixel, CanvasRequests& requests) override;
  QString describe() const override;

 private:
  int link_;
};

/// Where the far-point handle of a circle path sits: c + (c - x_1).
Eigen::Vector2d circleFarPoint(const TrajectoryPath& path, const Eigen::Vector2d& start);

}  // namespace redlab::gui
