#pragma once
/// \file
/// Draws a SceneDocument onto a QPainter through a ViewTransform, one layer per method, so
/// that the canvas (and the screenshots and frame benchmark) share one drawing. Where the
/// legend, the scale bar and the banner go is CanvasLayout's (canvas_layout.h), which the
/// canvas's hit tests ask too; the layers are defined in one file per kind of thing drawn.

#include <QPainter>
#include <QRectF>
#include <QSize>
#include <QString>

#include <cmath>
#include <optional>
#include <vector>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_layout.h"
#include "canvas/canvas_path_cache.h"
#include "canvas/canvas_style.h"
#include "canvas/label_placement.h"
#include "canvas/view_transform.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/session/session_types.h"

namespace redlab::gui {

class SceneDocument;

class CanvasPainter {
 public:
  /// `pathCache` keeps the thinned path of the run between paints (the canvas's own); without
  /// one the path is thinned at every paint.
  CanvasPainter(QPainter& painter, const ViewTransform& view, const SceneDocument& document,
                const style::Sizes& sizes, QSize viewport, CanvasPathCache* pathCache = nullptr);

  /// Everything, back to front.
  void drawAll(const CanvasHandle& hovered, const CanvasOverlays& overlays);

  void drawGrid();
  void drawScaleBar();
  void drawObstacles();
  /// The run's path (planned, travelled, ahead) or in live mode the trace; in trajectory mode
  /// also the scene's path with its handles (drawScenePath).
  void drawPaths(const CanvasHandle& hovered = {});
  /// Trajectory mode, a path other than the line: its outline from x_1 (dashed) and its
  /// handles, the polyline's points or the circle's centre and far point.
  void drawScenePath(const CanvasHandle& hovered);
  /// While the arm is edited: a square at each link's far end, the handle of its length.
  void drawLinkLengthHandles(const CanvasHandle& hovered);
  /// A path being drawn with the mouse (world points), before it is thinned.
  void drawStroke(const std::vector<Eigen::Vector2d>& stroke);
  void drawLimitGauges(const CanvasHandle& hovered);
  void drawArm();
  /// A lesson step's highlights, each a halo under what it names (canvas_highlight_painting.cpp).
  void drawHighlights(const std::vector<LessonHighlight>& highlights);
  /// The labels of an exercise's drawing: q1..qn at the joints, l1..ln beside the links.
  void drawArmLabels();
  /// A circle run's posture at the end of each cycle, as faint arms (the drift of Klein and
  /// Huang's repeatability lesson).
  void drawCycleGhosts(const std::vector<Eigen::VectorXd>& postures);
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
  /// The legend in `corner` of the viewport.
  void drawLegend(Qt::Corner corner = Qt::TopRightCorner);
  /// The legend in the box `box` (the canvas's while it is dragged), with the rows of
  /// `workspace` when given.
  void drawLegendIn(const QRectF& box, const WorkspaceOverlay* workspace = nullptr);
  /// An error over the canvas in `box` (bannerRect()), `opacity` 1 (opaque) to 0.
  void drawBanner(const QRectF& box, const QString& text, double opacity);

  /// The canvas's text: `base` at the pixel size of `sizes`.
  static QFont canvasFont(const QFont& base, const style::Sizes& sizes);
  /// The boxes of the joint-arrow labels drawn so far (rates and null-space direction), each
  /// clear of the links, the joints, the legend and the other labels.
  const std::vector<QRectF>& placedLabels() const { return placedLabels_; }
  /// The boxes of the obstacles' names ("O2") drawn so far, each clear of the markers drawn
  /// over them (markerPlacer()).
  const std::vector<QRectF>& obstacleLabels() const { return obstacleLabels_; }

 private:
  /// The layout of this painter's viewport in its current font.
  CanvasLayout layout() const;
  /// The SVD of the end-effector's position Jacobian J_e at the posture, computed on first use
  /// in a paint (the ellipse and the null-space direction share it).
  const JacobianAnalysis& positionJacobian();
  static bool finitePoint(const QPointF& p) { return std::isfinite(p.x()) && std::isfinite(p.y()); }
  void drawArrow(const QPointF& from, const QPointF& to, const QColor& colour, double width);
  /// One arrow per joint for a joint-space vector: arcs at revolute joints, straight arrows
  /// along prismatic ones; `labelFormat` takes the joint number, the value and the unit.
  void drawJointArrows(const Eigen::VectorXd& rates, const QColor& colour, const char* labelFormat,
                       double radius);
  void drawLabel(const QPointF& at, const QString& text, const QColor& colour);
  void drawLabelIn(const QRectF& box, const QString& text, const QColor& colour);
  /// The arm, the obstacles' bodies and the legend as places no label may cover (built on
  /// first use in a paint).
  LabelPlacer& labelPlacer();
  /// The markers drawn after the obstacles (the target, x_d at the cursor, the joints and the
  /// end-effector) as places an obstacle's name may not lie under.
  LabelPlacer markerPlacer() const;

  QPainter& p_;
  const ViewTransform& view_;
  const SceneDocument& document_;
  style::Sizes sizes_;
  QSize viewport_;
  CanvasPathCache* pathCache_;  ///< The canvas's, or nullptr
  QRectF legendBox_{};
  std::optional<LabelPlacer> labels_;
  std::vector<QRectF> placedLabels_;
  std::vector<QRectF> obstacleLabels_;
  std::optional<JacobianAnalysis> jacobian_;
};

}  // namespace redlab::gui
