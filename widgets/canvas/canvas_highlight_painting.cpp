// The layer of CanvasPainter that shows what a lesson step points at: a halo under a link, a
// joint, an obstacle, a joint's limit buffers or the target, wide and translucent so the thing
// itself stays visible on top of it; and the labels of an exercise's drawing of the arm.
#include <QPainterPath>

#include <algorithm>
#include <cmath>

#include "canvas/canvas_painter.h"
#include "controls/joint_gauge.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"

namespace redlab::gui {
namespace {

// How far the halo reaches past what it marks (px), before presentation mode's scale.
constexpr double kHaloReach = 9.0;
// The opaque band inside the rim of a halo along a link or a gauge, which the arm covers.
const QColor kBand{255, 226, 140};

}  // namespace

void CanvasPainter::drawHighlights(const std::vector<LessonHighlight>& highlights) {
  if (highlights.empty())
    return;
  const ArmModel& model = document_.model();
  const Eigen::VectorXd& q = document_.posture();
  const Eigen::Matrix2Xd points = framePoints(model, q);
  const double scale = sizes_.link / style::Sizes{}.link;
  const double reach = kHaloReach * scale;
  const double linkWidth = std::max(sizes_.link, view_.toPixels(SceneDocument::kLinkThickness));
  // A halo: the wide translucent band, then a thin rim along its edge where a shape allows.
  const auto haloPen = [](double width) {
    return QPen(style::kHighlightHalo, width, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
  };
  const auto ring = [&](const QPointF& centre, double radius) {
    p_.setBrush(style::kHighlightHalo);
    p_.setPen(QPen(style::kHighlightRim, 2.5 * scale));
    p_.drawEllipse(centre, radius, radius);
  };
  for (const LessonHighlight& mark : highlights) {
    switch (mark.kind) {
      case LessonHighlight::Kind::Link: {
        if (mark.index < 0 || mark.index >= model.dof())
          break;
        const QPointF a = view_.toPixels(points.col(mark.index));
        const QPointF b = view_.toPixels(points.col(mark.index + 1));
        p_.setBrush(Qt::NoBrush);
        p_.setPen(QPen(style::kHighlightRim, linkWidth + 2 * reach + 5 * scale, Qt::SolidLine,
                       Qt::RoundCap));
        p_.drawLine(a, b);
        p_.setPen(QPen(kBand, linkWidth + 2 * reach, Qt::SolidLine, Qt::RoundCap));
        p_.drawLine(a, b);
        break;
      }
      case LessonHighlight::Kind::Joint: {
        if (mark.index < 0 || mark.index >= model.dof())
          break;
        const bool prismatic = model.joints[mark.index].type == JointType::Prismatic;
        ring(view_.toPixels(points.col(mark.index)),
             (prismatic ? 1.7 : 1.0) * sizes_.joint + 2 * reach);
        break;
      }
      case LessonHighlight::Kind::Obstacle: {
        const auto& obstacles = document_.obstacles();
        if (mark.index < 0 || mark.index >= static_cast<int>(obstacles.size()))
          break;
        const Obstacle& obstacle = obstacles[mark.index];
        const QPointF centre = view_.toPixels(obstacle.centre);
        const double radius = view_.toPixels(obstacle.radius) + reach;
        p_.setBrush(Qt::NoBrush);
        p_.setPen(haloPen(2 * reach));
        p_.drawEllipse(centre, radius, radius);
        p_.setPen(QPen(style::kHighlightRim, 2.5 * scale, Qt::DashLine));
        p_.drawEllipse(centre, radius + reach, radius + reach);
        break;
      }
      case LessonHighlight::Kind::LimitBuffer: {
        if (mark.index < 0 || mark.index >= model.dof() || !model.joints[mark.index].limits)
          break;
        const JointLimits& limits = *model.joints[mark.index].limits;
        const JointGauge gauge(model, q, mark.index, view_);
        // The buffer zones of Eq. 2.74 under a band three times the gauge's zone width.
        const auto band = [&](double from, double to) { gauge.drawSpan(p_, from, to); };
        const double tau = limits.buffer;
        for (const QPen& pen :
             {QPen(style::kHighlightRim, 9.0 + 2 * reach + 5 * scale, Qt::SolidLine, Qt::RoundCap),
              QPen(kBand, 9.0 + 2 * reach, Qt::SolidLine, Qt::RoundCap)}) {
          p_.setBrush(Qt::NoBrush);
          p_.setPen(pen);
          if (std::isfinite(limits.lower))
            band(limits.lower, std::min(limits.upper, limits.lower + tau));
          if (std::isfinite(limits.upper))
            band(std::max(limits.lower, limits.upper - tau), limits.upper);
        }
        break;
      }
      case LessonHighlight::Kind::Target: {
        // Rates mode has no target to reach: its x-dot starts at the end-effector.
        const Eigen::Vector2d at = document_.mode() == RunMode::Rates
                                       ? Eigen::Vector2d(document_.endEffector().head<2>())
                                       : Eigen::Vector2d(document_.target().head<2>());
        const QPointF centre = view_.toPixels(at);
        if (finitePoint(centre))
          ring(centre, 12.0 + 6.0 + 2 * reach);
        break;
      }
      case LessonHighlight::Kind::Matrix:
        break;  // the matrix inspector's
    }
  }
}

void CanvasPainter::drawArmLabels() {
  const ArmModel& model = document_.model();
  const Eigen::Matrix2Xd points = framePoints(model, document_.posture());
  LabelPlacer& labels = labelPlacer();
  const QFontMetricsF metrics(p_.font());
  const double gap = sizes_.joint + 6.0;
  for (int i = 0; i < model.dof(); ++i) {
    const QPointF a = view_.toPixels(points.col(i));
    const QPointF b = view_.toPixels(points.col(i + 1));
    QPointF along = b - a;
    const double length = std::hypot(along.x(), along.y());
    // A link of no length points nowhere: its joint's label goes above it.
    along = length > 1e-9 ? along / length : QPointF(1.0, 0.0);
    const QPointF normal(along.y(), -along.x());  // left of the link, on screen
    const QColor ink = style::kBlue.darker(140);
    // The joint's variable just past the joint, on the side of the link's left.
    const QString joint = QString("q%1").arg(i + 1);
    const QSizeF jointSize(metrics.horizontalAdvance(joint) + 6, metrics.height() + 4);
    const QPointF jointSide = normal + 0.4 * along;
    const QRectF jointBox =
        labels.place(a, jointSize, std::atan2(jointSide.y(), jointSide.x()), gap);
    drawLabelIn(jointBox, joint, ink);
    // The link's length at its middle, on the other side; a link of no length (the PRR arm's
    // first, where the slide is the joint) has none to name.
    if (model.joints[i].length <= 0.0)
      continue;
    const QString link = QString("l%1").arg(i + 1);
    const QSizeF linkSize(metrics.horizontalAdvance(link) + 6, metrics.height() + 4);
    const QPointF middle = 0.5 * (a + b);
    const QRectF linkBox =
        labels.place(middle, linkSize, std::atan2(-normal.y(), -normal.x()), gap);
    drawLabelIn(linkBox, link, ink);
  }
}

}  // namespace redlab::gui
