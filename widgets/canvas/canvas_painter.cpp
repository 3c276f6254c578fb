// CanvasPainter's frame and what every layer shares: drawAll(), the grid, the scale bar, the
// legend, the banner, and the arrows and labels the layers draw with. The layers themselves
// live beside it, one file for what each draws: canvas_scene_painting.cpp (obstacles, paths,
// target), canvas_arm_painting.cpp (arm, gauges, ghosts), canvas_rate_painting.cpp (rates,
// ellipse, null-space direction) and canvas_path_painting.cpp (what can be reshaped).
#include "canvas/canvas_painter.h"

#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "canvas/canvas_layout.h"
#include "canvas/canvas_legend.h"
#include "canvas/joint_size.h"
#include "canvas/label_placement.h"
#include "canvas/workspace_overlay.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::gui {

CanvasPainter::CanvasPainter(QPainter& painter, const ViewTransform& view,
                             const SceneDocument& document, const style::Sizes& sizes,
                             QSize viewport, CanvasPathCache* pathCache)
    : p_(painter),
      view_(view),
      document_(document),
      sizes_(sizes),
      viewport_(viewport),
      pathCache_(pathCache) {}

void CanvasPainter::drawAll(const CanvasHandle& hovered, const CanvasOverlays& overlays) {
  p_.setRenderHint(QPainter::Antialiasing, true);
  p_.fillRect(QRect(QPoint(0, 0), viewport_), style::kBackground);
  p_.setFont(canvasFont(p_.font(), sizes_));
  if (overlays.legend)
    legendBox_ = layout().legendRect(legendEntries(document_.mode(), overlays.workspace),
                                     overlays.legendCorner);
  drawGrid();
  if (overlays.workspace)
    overlays.workspace->paint(p_, view_, viewport_);
  drawObstacles();
  drawPaths(hovered);
  drawLimitGauges(hovered);
  drawHighlights(overlays.highlights);
  drawGhosts();
  drawArm();
  if (overlays.armLabels)
    drawArmLabels();
  if (overlays.armEditing)
    drawLinkLengthHandles(hovered);
  drawCriticalPoints();
  if (overlays.manipulability)
    drawManipulability();
  if (overlays.nullSpace)
    drawNullSpace();
  if (overlays.rates && !overlays.ratesHidden)
    drawJointRates();
  if (document_.mode() == RunMode::Rates)
    drawTaskRate(hovered.kind == CanvasHandle::Kind::TaskRate);
  else
    drawTarget(hovered.kind == CanvasHandle::Kind::Target);
  drawScaleBar();
  if (overlays.legend)
    drawLegendIn(legendBox_, overlays.workspace);
}

void CanvasPainter::drawGrid() {
  const double step = niceStep(view_.toWorld(60.0));
  const Eigen::Vector2d low = view_.toWorld(QPointF(0, viewport_.height()));
  const Eigen::Vector2d high = view_.toWorld(QPointF(viewport_.width(), 0));
  const QPen minor(style::kGrid, 1.0);
  const QPen major(style::kGridMajor, 1.0);
  for (double x = std::floor(low.x() / step) * step; x <= high.x(); x += step) {
    const bool isMajor = std::abs(std::remainder(x, 5.0 * step)) < 1e-9 * step;
    p_.setPen(isMajor ? major : minor);
    const double px = view_.toPixels(Eigen::Vector2d(x, 0.0)).x();
    p_.drawLine(QPointF(px, 0), QPointF(px, viewport_.height()));
  }
  for (double y = std::floor(low.y() / step) * step; y <= high.y(); y += step) {
    const bool isMajor = std::abs(std::remainder(y, 5.0 * step)) < 1e-9 * step;
    p_.setPen(isMajor ? major : minor);
    const double py = view_.toPixels(Eigen::Vector2d(0.0, y)).y();
    p_.drawLine(QPointF(0, py), QPointF(viewport_.width(), py));
  }
  // The world axes through the base.
  p_.setPen(QPen(QColor(150, 150, 150), 1.5));
  const QPointF o = view_.toPixels(Eigen::Vector2d::Zero());
  p_.drawLine(QPointF(0, o.y()), QPointF(viewport_.width(), o.y()));
  p_.drawLine(QPointF(o.x(), 0), QPointF(o.x(), viewport_.height()));
}

void CanvasPainter::drawScaleBar() {
  const ScaleBar bar = layout().scaleBar(view_);
  const QPointF start = bar.start;
  const double px = bar.pixels;
  p_.setPen(QPen(style::kBlack, 3.0, Qt::SolidLine, Qt::FlatCap));
  p_.drawLine(start, start + QPointF(px, 0));
  p_.drawLine(start + QPointF(0, -6), start + QPointF(0, 6));
  p_.drawLine(start + QPointF(px, -6), start + QPointF(px, 6));
  p_.drawText(bar.labelBox, Qt::AlignCenter, formatLength(bar.metres));
}

CanvasLayout CanvasPainter::layout() const {
  return CanvasLayout(viewport_, p_.font());
}

QFont CanvasPainter::canvasFont(const QFont& base, const style::Sizes& sizes) {
  QFont font = base;
  font.setPixelSize(static_cast<int>(sizes.font));
  return font;
}

void CanvasPainter::drawLegend(Qt::Corner corner) {
  drawLegendIn(layout().legendRect(legendEntries(document_.mode()), corner));
}

void CanvasPainter::drawLegendIn(const QRectF& box, const WorkspaceOverlay* workspace) {
  using M = LegendMetrics;
  const FittedLegend legend =
      fitLegend(legendEntries(document_.mode(), workspace), p_.font(), viewport_);
  if (legend.rows.empty() || box.isEmpty())
    return;
  p_.save();
  p_.setFont(legend.font);
  const QFontMetricsF metrics(legend.font);
  const double lineHeight = metrics.height() + M::kRowGap;
  p_.setPen(QPen(QColor(200, 200, 200), 1.0));
  p_.setBrush(QColor(255, 255, 255, 225));
  p_.drawRoundedRect(box, 6, 6);
  double y = box.top() + M::kPadding + lineHeight / 2;
  for (const LegendEntry& entry : legend.rows) {
    if (entry.swatch.style() == Qt::NoBrush) {
      p_.setPen(QPen(entry.colour, 4.0, entry.style, Qt::FlatCap));
      p_.drawLine(QPointF(box.left() + M::kSampleLeft, y),
                  QPointF(box.left() + M::kSampleRight, y));
    } else {
      p_.setPen(QPen(QColor(170, 170, 170), 1.0));
      p_.setBrush(entry.swatch);
      p_.drawRect(QRectF(box.left() + M::kSampleLeft, y - 0.3 * lineHeight,
                         M::kSampleRight - M::kSampleLeft, 0.6 * lineHeight));
    }
    p_.setPen(style::kBlack);
    p_.drawText(QPointF(box.left() + M::kTextLeft, y + metrics.ascent() / 2 - 2), entry.text);
    y += lineHeight;
  }
  p_.restore();
}

void CanvasPainter::drawBanner(const QRectF& box, const QString& text, double opacity) {
  if (text.isEmpty() || opacity <= 0.0 || box.isEmpty())
    return;
  p_.save();
  p_.setOpacity(std::clamp(opacity, 0.0, 1.0));
  p_.setPen(QPen(style::kVermillion.darker(130), 2.0));
  p_.setBrush(QColor(255, 240, 230, 240));
  p_.drawRoundedRect(box, 6, 6);
  p_.setPen(QColor(150, 40, 0));
  constexpr double pad = CanvasLayout::kBannerPadding;
  const QRectF inside = box.adjusted(pad, pad, -pad, -pad);
  p_.setClipRect(inside.adjusted(0, -1, 0, 1));
  p_.drawText(inside, Qt::TextWordWrap | Qt::AlignLeft | Qt::AlignTop, text);
  p_.restore();
}

void CanvasPainter::drawArrow(const QPointF& from, const QPointF& to, const QColor& colour,
                              double width) {
  const QPointF d = to - from;
  const double length = std::hypot(d.x(), d.y());
  if (length < 1e-6 || !finitePoint(from) || !finitePoint(to))
    return;
  p_.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap));
  p_.drawLine(from, to);
  const QPointF u = d / length;
  const QPointF n(-u.y(), u.x());
  const double head = 4.0 + 2.5 * width;
  QPolygonF tip;
  tip << to << to - head * u + 0.5 * head * n << to - head * u - 0.5 * head * n;
  p_.setBrush(colour);
  p_.setPen(Qt::NoPen);
  p_.drawPolygon(tip);
}

void CanvasPainter::drawLabel(const QPointF& at, const QString& text, const QColor& colour) {
  const QFontMetricsF metrics(p_.font());
  drawLabelIn(QRectF(at.x() - 3, at.y() - metrics.ascent() - 2, metrics.horizontalAdvance(text) + 6,
                     metrics.height() + 4),
              text, colour);
}

void CanvasPainter::drawLabelIn(const QRectF& box, const QString& text, const QColor& colour) {
  const QFontMetricsF metrics(p_.font());
  p_.setPen(Qt::NoPen);
  p_.setBrush(QColor(255, 255, 255, 210));
  p_.drawRoundedRect(box, 3, 3);
  p_.setPen(colour);
  p_.drawText(QPointF(box.left() + 3, box.top() + 2 + metrics.ascent()), text);
}

LabelPlacer& CanvasPainter::labelPlacer() {
  if (labels_)
    return *labels_;
  labels_.emplace(QRectF(QPointF(0, 0), viewport_));
  // The arm as drawArm() draws it, with a few pixels to spare: no label may cover a link or a
  // joint.
  const ArmModel& model = document_.model();
  const Eigen::Matrix2Xd points = framePoints(model, document_.posture());
  const double width = std::max(sizes_.link, view_.toPixels(SceneDocument::kLinkThickness));
  constexpr double kSpare = 3.0;
  const double joint = jointRadius(sizes_.joint, model, document_.posture(), view_);
  for (int i = 0; i < model.dof(); ++i) {
    const bool prismatic = model.joints[i].type == JointType::Prismatic;
    labels_->avoidSegment(view_.toPixels(points.col(i)), view_.toPixels(points.col(i + 1)),
                          0.5 * (prismatic ? width + 6 : width) + kSpare);
    // A prismatic joint is a square of side 2.4 r: the disc around it.
    labels_->avoidDisc(view_.toPixels(points.col(i)),
                       (prismatic ? 1.7 : 1.0) * joint + 1.25 + kSpare);
  }
  labels_->avoidDisc(view_.toPixels(points.col(model.dof())), 1.3 * joint + 1.25 + kSpare);
  // An obstacle's body: a joint-rate label over it would hide what holds the arm.
  for (const Obstacle& obstacle : document_.obstacles())
    labels_->avoidDisc(view_.toPixels(obstacle.centre),
                       view_.toPixels(obstacle.effectiveBodyRadius()) + kSpare);
  if (!legendBox_.isEmpty())
    labels_->avoidRect(legendBox_);
  return *labels_;
}

LabelPlacer CanvasPainter::markerPlacer() const {
  LabelPlacer markers(QRectF(QPointF(0, 0), viewport_));
  constexpr double kSpare = 2.0;
  // drawTarget(): a ring of 12 px (15 hovered) with ticks 6 px beyond it.
  if (document_.mode() != RunMode::Rates)
    markers.avoidDisc(view_.toPixels(document_.target().head<2>()), 15.0 + 6.0 + kSpare);
  if (document_.mode() == RunMode::Trajectory && document_.trajectory())
    if (const std::optional<Eigen::Vector2d> desired =
            document_.session().desiredPositionAtCursor())
      markers.avoidDisc(view_.toPixels(*desired), 6.0 + kSpare);  // the x_d diamond
  const ArmModel& model = document_.model();
  const Eigen::Matrix2Xd points = framePoints(model, document_.posture());
  const double joint = jointRadius(sizes_.joint, model, document_.posture(), view_);
  for (int i = 0; i < model.dof(); ++i)
    markers.avoidDisc(view_.toPixels(points.col(i)),
                      (model.joints[i].type == JointType::Prismatic ? 1.7 : 1.0) * joint + kSpare);
  markers.avoidDisc(view_.toPixels(points.col(model.dof())), 1.3 * joint + 1.25 + kSpare);
  return markers;
}

}  // namespace redlab::gui
