#pragma once
/// \file
/// Draws a SceneDocument onto a QPainter through a ViewTransform, one layer per method, so
/// that the canvas (and the screenshots and frame benchmark) share one drawing.

#include <QPainter>
#include <QSize>

#include "arm_canvas.h"
#include "canvas_style.h"
#include "view_transform.h"

namespace redlab::gui {

class SceneDocument;

class CanvasPainter {
 public:
  CanvasPainter(QPainter& painter, const ViewTransform& view, const SceneDocument& document,
                const style::Sizes& sizes, QSize viewport);

  /// Everything, back to front.
  void drawAll(const CanvasHandle& hovered, const CanvasOverlays& overlays);

  void drawGrid();
  void drawScaleBar();
  void drawObstacles();
  void drawPaths();
  void drawLimitGauges(const CanvasHandle& hovered);
  void drawArm();
  /// Compare mode: the variants' arms, thinner, dashed, one colour each.
  void drawGhosts();
  void drawCriticalPoints();
  void drawJointRates();
  /// The velocity (manipulability) ellipse at the end-effector.
  void drawManipulability();
  /// A unit null-space direction of J_e as joint arrows (the self-motion).
  void drawNullSpace();
  void drawTarget(bool hovered);
  /// Rates mode: x-dot as an arrow at the end-effector, and what the method achieved.
  void drawTaskRate(bool hovered);
  void drawLegend();

 private:
  void drawArrow(const QPointF& from, const QPointF& to, const QColor& colour, double width);
  /// One arrow per joint for a joint-space vector: arcs at revolute joints, straight arrows
  /// along prismatic ones; `labelFormat` takes the joint number, the value and the unit.
  void drawJointArrows(const Eigen::VectorXd& rates, const QColor& colour, const char* labelFormat,
                       double radius);
  void drawLabel(const QPointF& at, const QString& text, const QColor& colour);

  QPainter& p_;
  const ViewTransform& view_;
  const SceneDocument& document_;
  style::Sizes sizes_;
  QSize viewport_;
};

}  // namespace redlab::gui
