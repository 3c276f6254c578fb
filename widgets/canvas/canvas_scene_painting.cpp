// The layers of CanvasPainter that show the scene around the arm: the obstacles with their
// walls and critical points, the run's path (or the live trace) and the target.
#include <QFontMetricsF>
#include <QPainterPath>

#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "canvas/canvas_painter.h"
#include "canvas/label_placement.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"
#include "redlab/methods/tasks/obstacle_task.h"

namespace redlab::gui {
namespace {

// A polyline in pixels; a single point as a dot (a zero-length round-capped line), as the run's
// first step looks with the cursor at its start.
void drawPixelPolyline(QPainter& painter, std::vector<QPointF> points) {
  if (points.size() == 1)
    points.push_back(points.front());
  if (!points.empty())
    painter.drawPolyline(points.data(), static_cast<int>(points.size()));
}

}  // namespace

void CanvasPainter::drawObstacles() {
  if (document_.anyObstacleMoving()) {
    // The walls the moving obstacles bounce off (Box2D, obstacle_motion.h).
    const QRectF walls(view_.toPixels(Eigen::Vector2d(document_.obstacleMotion().lower().x(),
                                                      document_.obstacleMotion().upper().y())),
                       view_.toPixels(Eigen::Vector2d(document_.obstacleMotion().upper().x(),
                                                      document_.obstacleMotion().lower().y())));
    p_.setBrush(Qt::NoBrush);
    p_.setPen(QPen(QColor(120, 120, 120), 3.0, Qt::DashDotLine));
    p_.drawRect(walls);
  }
  const CollisionReport& report = document_.collisions();
  const auto& obstacles = document_.obstacles();
  // The names go where no marker drawn later (the target, the arm's joints) lies over them.
  LabelPlacer markers = markerPlacer();
  const QFontMetricsF metrics(p_.font());
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    const Obstacle& obstacle = obstacles[i];
    bool touched = false;
    for (const LinkObstacleContact& pair : report.pairs)
      touched = touched || (pair.obstacle == static_cast<int>(i) && pair.overlapping);
    const QPointF centre = view_.toPixels(obstacle.centre);
    const double influence = view_.toPixels(obstacle.radius);
    const double body = view_.toPixels(obstacle.effectiveBodyRadius());
    // Surface of influence: where avoidance switches on (Eq. 2.105).
    QColor fill = style::kSkyBlue;
    fill.setAlpha(40);
    p_.setBrush(fill);
    p_.setPen(QPen(style::kSkyBlue, 2.0, Qt::DashLine));
    p_.drawEllipse(centre, influence, influence);
    // The body Box2D checks.
    p_.setBrush(touched ? style::kPurple : style::kObstacleBody);
    p_.setPen(QPen(touched ? style::kVermillion : QColor(90, 90, 90), touched ? 3.0 : 1.5));
    p_.drawEllipse(centre, body, body);
    const QString name = QString("O%1").arg(i + 1);
    const QSizeF size(metrics.horizontalAdvance(name) + 6, metrics.height() + 4);
    QRectF box(centre - QPointF(0.5 * size.width(), 0.5 * size.height()), size);
    if (markers.isClear(box)) {
      markers.avoidRect(box);
      p_.setPen(style::kBlack);
      p_.drawText(box, Qt::AlignCenter, name);
    } else {
      // Off its centre, on a white box: next to the body rather than under the marker.
      box = markers.place(centre, size, -0.5 * kPi, 0.0);
      drawLabelIn(box, name, style::kBlack);
    }
    obstacleLabels_.push_back(box);
    if (obstacle.velocity.norm() > 0.0) {
      const Eigen::Vector2d ahead = obstacle.centre + obstacle.velocity;  // one second ahead
      drawArrow(centre, view_.toPixels(ahead), style::kSkyBlue.darker(150), 2.5);
    }
  }
}

void CanvasPainter::drawPaths(const CanvasHandle& hovered) {
  if (document_.mode() == RunMode::Rates)
    return;  // the arm stands still
  const double width = sizes_.path;
  if (document_.mode() == RunMode::Trajectory)
    drawScenePath(hovered);
  if (document_.mode() == RunMode::Trajectory && document_.trajectory()) {
    const TrajectoryResult& run = *document_.trajectory();
    const LabSession& session = document_.session();
    if (session.plannedPath().empty()) {
      // The planned straight line x_1 -> x^d (Eq. 2.67).
      p_.setPen(QPen(style::kBlack, 1.5, Qt::DashLine));
      p_.drawLine(view_.toPixels(document_.plannedStart().head<2>()),
                  view_.toPixels(document_.plannedTarget().head<2>()));
    } else {
      // A polyline or circle (drawn by drawScenePath): where x_d is at the cursor.
      drawCycleGhosts(session.cyclePostures());
      if (const std::optional<Eigen::Vector2d> desired = session.desiredPositionAtCursor()) {
        const QPointF at = view_.toPixels(*desired);
        p_.setPen(QPen(style::kBlack, 1.5));
        p_.setBrush(QColor(255, 255, 255));
        p_.drawPolygon(QPolygonF(
            {at + QPointF(0, -6), at + QPointF(6, 0), at + QPointF(0, 6), at + QPointF(-6, 0)}));
      }
    }
    // Thinned in pixels (series_decimation.h): a run of 10^6 steps draws the few thousand
    // points its pixels can show. Split at the cursor, whose own point ends the path travelled
    // and starts the path ahead, so that the two join.
    CanvasPathCache uncached;  // a painter without a cache (an image export) thins once
    const ThinnedPath& path = (pathCache_ ? *pathCache_ : uncached).path(run.history, view_);
    const int cursor = std::clamp(document_.cursor(), 0, std::max(run.size() - 1, 0));
    const auto split =
        std::upper_bound(path.samples.begin(), path.samples.end(), cursor) - path.samples.begin();
    std::vector<QPointF> travelled(path.points.begin(), path.points.begin() + split);
    std::vector<QPointF> ahead;
    if (run.size() > 0) {
      const QPointF atCursor = view_.toPixels(run.history.x().col(cursor).head<2>());
      if (finitePoint(atCursor)) {
        travelled.push_back(atCursor);
        ahead.push_back(atCursor);
      }
    }
    ahead.insert(ahead.end(), path.points.begin() + split, path.points.end());
    p_.setBrush(Qt::NoBrush);
    QColor faint = style::kGreen;
    faint.setAlpha(90);
    p_.setPen(QPen(faint, width, Qt::DotLine, Qt::RoundCap));
    if (ahead.size() >= 2)
      drawPixelPolyline(p_, std::move(ahead));
    p_.setPen(QPen(style::kGreen, width, Qt::SolidLine, Qt::RoundCap));
    drawPixelPolyline(p_, std::move(travelled));
    return;
  }
  // Live: the path actually travelled over the trace window, and the line to the target.
  QPainterPath travelled;
  for (const TraceSample& sample : document_.trace()) {
    if (sample.x.size() < 2)
      continue;
    const QPointF point = view_.toPixels(sample.x.head<2>());
    if (!finitePoint(point))
      continue;
    if (travelled.elementCount() == 0)
      travelled.moveTo(point);
    else
      travelled.lineTo(point);
  }
  p_.setBrush(Qt::NoBrush);
  p_.setPen(QPen(style::kGreen, width, Qt::SolidLine, Qt::RoundCap));
  p_.drawPath(travelled);
  p_.setPen(QPen(style::kBlack, 1.5, Qt::DashLine));
  p_.drawLine(view_.toPixels(document_.endEffector().head<2>()),
              view_.toPixels(document_.target().head<2>()));
}

void CanvasPainter::drawCriticalPoints() {
  if (!document_.taskEnabled(SceneTask::Obstacles))
    return;
  const ArmModel& model = document_.model();
  const Eigen::VectorXd& q = document_.posture();
  for (const Obstacle& obstacle : document_.obstacles()) {
    // Every active pair shows its point and avoidance direction; of the inactive ones only
    // the nearest, so that many links and obstacles do not bury the arm in dotted lines.
    std::optional<CriticalPoint> nearest;
    for (int link = 0; link < model.dof(); ++link) {
      if (!obstacle.guards(link) || linkLength(model, q, link) <= 0.0)
        continue;
      const CriticalPoint cp =
          criticalPoint(model, q, link, obstacle, document_.criticalPointRule());
      if (cp.distance < obstacle.radius) {
        // The avoidance direction u_i (Eq. 2.103): the task keeps the point from moving
        // against it.
        const QPointF point = view_.toPixels(cp.point);
        drawArrow(point, view_.toPixels(cp.point + 0.12 * cp.direction), style::kOrange, 3.5);
        p_.setPen(QPen(style::kBlack, 1.5));
        p_.setBrush(style::kOrange);
        p_.drawEllipse(point, 5.0, 5.0);
      } else if (!nearest || cp.distance < nearest->distance) {
        nearest = cp;
      }
    }
    if (!nearest)
      continue;
    const QPointF point = view_.toPixels(nearest->point);
    if (!finitePoint(point))
      continue;
    QColor faint = style::kOrange;
    faint.setAlpha(110);
    p_.setPen(QPen(faint, 1.2, Qt::DotLine));
    p_.drawLine(point, view_.toPixels(obstacle.centre));
    p_.setPen(QPen(style::kBlack, 1.5));
    p_.setBrush(QColor(255, 255, 255));
    p_.drawEllipse(point, 5.0, 5.0);
  }
}

void CanvasPainter::drawTarget(bool hovered) {
  const QPointF c = view_.toPixels(document_.target().head<2>());
  if (!finitePoint(c))
    return;
  const double r = hovered ? 15.0 : 12.0;
  p_.setPen(QPen(style::kVermillion, 3.0));
  p_.setBrush(Qt::NoBrush);
  p_.drawEllipse(c, r, r);
  p_.drawLine(c + QPointF(-r - 6, 0), c + QPointF(-r + 5, 0));
  p_.drawLine(c + QPointF(r - 5, 0), c + QPointF(r + 6, 0));
  p_.drawLine(c + QPointF(0, -r - 6), c + QPointF(0, -r + 5));
  p_.drawLine(c + QPointF(0, r - 5), c + QPointF(0, r + 6));
  QColor fill = style::kVermillion;
  fill.setAlpha(70);
  p_.setBrush(fill);
  p_.setPen(Qt::NoPen);
  p_.drawEllipse(c, 4.0, 4.0);
}

}  // namespace redlab::gui
