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
  void drawAll(const CanvasHandle& hovered, bool showRates);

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
  void drawTarget(bool hovered);
  /// Rates mode: x-dot as an arrow at the end-effector, and what the method achieved.
  void drawTaskRate(bool hovered);
  void drawLegend();

 private:
  void drawArrow(const QPointF& from, const QPointF& to, const QColor& colour, double width);
  void drawLabel(const QPointF& at, const QString& text, const QColor& colour);

  QPainter& p_;
  const ViewTransform& view_;
  const SceneDocument& document_;
  style::Sizes sizes_;
  QSize viewport_;
};

}  // namespace redlab::gui
