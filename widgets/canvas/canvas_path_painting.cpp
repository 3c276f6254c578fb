// The layers of CanvasPainter that show what can be reshaped: the scene's path with its
// handles, the links' length handles and a path being drawn (canvas_painter.h).
#include <QPainterPath>

#include "canvas/canvas_painter.h"
#include "canvas/path_handles.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/trajectory_path.h"

namespace redlab::gui {
namespace {

bool isHovered(const CanvasHandle& hovered, CanvasHandle::Kind kind, int index = -1) {
  return hovered.kind == kind && hovered.index == index;
}

}  // namespace

void CanvasPainter::drawScenePath(const CanvasHandle& hovered) {
  const TrajectoryPath& path = document_.scenario().plan.path;
  if (path.type == PathType::Line)
    return;  // drawn from the run's start to its target once planned
  const Eigen::Vector2d start = document_.session().pathStart();
  QPolygonF outline;
  for (const Eigen::Vector2d& point : pathOutline(path, start))
    outline << view_.toPixels(point);
  p_.setBrush(Qt::NoBrush);
  p_.setPen(QPen(style::kBlack, 1.5, Qt::DashLine));
  p_.drawPolyline(outline);

  const double size = sizes_.handle;
  auto dot = [&](const Eigen::Vector2d& at, bool hot) {
    p_.setPen(QPen(style::kBlack, hot ? 2.5 : 1.5));
    p_.setBrush(hot ? QColor(255, 220, 120) : QColor(255, 255, 255));
    p_.drawEllipse(view_.toPixels(at), size, size);
  };
  if (path.type == PathType::Polyline) {
    for (int i = 0; i < static_cast<int>(path.points.size()); ++i)
      dot(path.points[i], isHovered(hovered, CanvasHandle::Kind::PathVertex, i));
    return;
  }
  // The circle: a cross at the centre, a dot at the point opposite x_1 (its size).
  const QPointF centre = view_.toPixels(path.centre);
  const bool hot = isHovered(hovered, CanvasHandle::Kind::CircleCentre);
  p_.setPen(QPen(style::kBlack, hot ? 3.0 : 2.0));
  p_.drawLine(centre + QPointF(-size, -size), centre + QPointF(size, size));
  p_.drawLine(centre + QPointF(-size, size), centre + QPointF(size, -size));
  dot(circleFarPoint(path, start), isHovered(hovered, CanvasHandle::Kind::CircleRadius));
}

void CanvasPainter::drawLinkLengthHandles(const CanvasHandle& hovered) {
  const Eigen::Matrix2Xd points = framePoints(document_.model(), document_.posture());
  const double half = LinkLengthHandle::kShapeSize;
  for (int link = 0; link + 1 < points.cols(); ++link) {
    const QPointF end = view_.toPixels(LinkLengthHandle::position(document_, view_, link));
    const bool hot = isHovered(hovered, CanvasHandle::Kind::LinkLength, link);
    // The last link's handle stands off the tip (LinkLengthHandle::kTipClearance): a dotted
    // line ties it to the link it lengthens.
    const QPointF linkEnd = view_.toPixels(points.col(link + 1));
    if (end != linkEnd) {
      p_.setPen(QPen(style::kBlack, 1.0, Qt::DotLine));
      p_.drawLine(linkEnd, end);
    }
    p_.setPen(QPen(style::kBlack, hot ? 2.5 : 1.5));
    p_.setBrush(hot ? QColor(255, 220, 120) : QColor(255, 255, 255));
    p_.drawRect(QRectF(end.x() - half, end.y() - half, 2 * half, 2 * half));
  }
}

void CanvasPainter::drawStroke(const std::vector<Eigen::Vector2d>& stroke) {
  if (stroke.empty())
    return;
  QPainterPath drawn(view_.toPixels(stroke.front()));
  for (const Eigen::Vector2d& point : stroke)
    drawn.lineTo(view_.toPixels(point));
  p_.setBrush(Qt::NoBrush);
  p_.setPen(QPen(QColor(200, 80, 0), sizes_.path, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
  p_.drawPath(drawn);
}

}  // namespace redlab::gui
