#include "canvas/canvas_painter.h"

#include <QPainterPath>

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>
#include <vector>

#include "canvas/label_placement.h"
#include "canvas/workspace_overlay.h"
#include "controls/joint_gauge.h"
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

// A "nice" grid spacing (1, 2 or 5 times a power of ten metres) near `approx`.
double niceStep(double approx) {
  const double power = std::pow(10.0, std::floor(std::log10(approx)));
  for (double factor : {1.0, 2.0, 5.0, 10.0})
    if (factor * power >= approx)
      return factor * power;
  return 10.0 * power;
}

QString formatLength(double metres) {
  if (metres < 0.01)
    return QString("%1 mm").arg(metres * 1e3, 0, 'g', 3);
  if (metres < 1.0)
    return QString("%1 cm").arg(metres * 1e2, 0, 'g', 3);
  return QString("%1 m").arg(metres, 0, 'g', 3);
}

QColor blend(const QColor& a, const QColor& b, double t) {
  t = std::clamp(t, 0.0, 1.0);
  return QColor::fromRgbF(a.redF() + t * (b.redF() - a.redF()),
                          a.greenF() + t * (b.greenF() - a.greenF()),
                          a.blueF() + t * (b.blueF() - a.blueF()));
}

bool finitePoint(const QPointF& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

// The legend's place: this far from the viewport's edges, and above the scale bar.
constexpr double kLegendMargin = 10.0;
constexpr double kScaleBarHeight = 56.0;
// The error banner: its padding and at most this many lines of text.
constexpr double kBannerPadding = 10.0;
constexpr double kBannerMaxLines = 4.0;
// What hiding a joint, the tip or the target costs a banner's place, against a point of a link.
constexpr double kBannerMarkCost = 8.0;
// A banner is never squeezed narrower than this beside something it must not cover.
constexpr double kBannerNarrowest = 240.0;

struct LegendEntry {
  QColor colour;
  Qt::PenStyle style;
  QString text;
  QBrush swatch{Qt::NoBrush};  ///< A filled box instead of the line (an area's shading)
};

// The legend's lines: rates mode shows x-dot and what was achieved, the others the paths.
const std::vector<LegendEntry>& modeLegendEntries(RunMode mode) {
  static const std::vector<LegendEntry> live = {
      {style::kVermillion, Qt::SolidLine, "target x^d"},
      {style::kGreen, Qt::SolidLine, "path travelled"},
      {style::kBlack, Qt::DashLine, "planned path x_d(t)"},
      {style::kSkyBlue, Qt::DashLine, "surface of influence"},
      {style::kOrange, Qt::SolidLine, "critical point, avoidance direction"},
      {style::kBuffer, Qt::SolidLine, "limit buffer (red: weight W_0)"},
      {style::kPurple, Qt::SolidLine, "joint rates dq/dt"},
  };
  static const std::vector<LegendEntry> velocity = {
      {style::kBlack, Qt::SolidLine, "desired ẋ (drag its tip)"},
      {style::kGreen, Qt::DashLine, "achieved J_e dq/dt = ẋ + e"},
      {style::kPurple, Qt::SolidLine, "joint rates dq/dt"},
      {style::kBuffer, Qt::SolidLine, "limit buffer (red: weight W_0)"},
  };
  return mode == RunMode::Rates ? velocity : live;
}

// The mode's lines, then the workspace shading's swatches when shown.
std::vector<LegendEntry> legendEntries(RunMode mode, const WorkspaceOverlay* workspace) {
  std::vector<LegendEntry> entries = modeLegendEntries(mode);
  if (workspace)
    for (const WorkspaceLegendRow& row : workspace->legendRows())
      entries.push_back({style::kBlack, Qt::SolidLine, row.text, row.swatch});
  return entries;
}

}  // namespace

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
    legendBox_ = legendRect(document_.mode(), p_.font(), viewport_, overlays.legendCorner,
                            overlays.workspace);
  drawGrid();
  if (overlays.workspace)
    overlays.workspace->paint(p_, view_, viewport_);
  drawObstacles();
  drawPaths(hovered);
  drawLimitGauges(hovered);
  drawGhosts();
  drawArm();
  if (overlays.armEditing)
    drawLinkLengthHandles(hovered);
  drawCriticalPoints();
  if (overlays.manipulability)
    drawManipulability();
  if (overlays.nullSpace)
    drawNullSpace();
  if (overlays.rates)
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
  const double length = niceStep(view_.toWorld(120.0));
  const double px = view_.toPixels(length);
  const QPointF start(20, viewport_.height() - 24);
  p_.setPen(QPen(style::kBlack, 3.0, Qt::SolidLine, Qt::FlatCap));
  p_.drawLine(start, start + QPointF(px, 0));
  p_.drawLine(start + QPointF(0, -6), start + QPointF(0, 6));
  p_.drawLine(start + QPointF(px, -6), start + QPointF(px, 6));
  p_.drawText(QRectF(start.x(), start.y() - 28, px, 20), Qt::AlignCenter, formatLength(length));
}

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
    p_.setPen(style::kBlack);
    p_.drawText(QRectF(centre.x() - 30, centre.y() - 10, 60, 20), Qt::AlignCenter,
                QString("O%1").arg(i + 1));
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

void CanvasPainter::drawLimitGauges(const CanvasHandle& hovered) {
  const ArmModel& model = document_.model();
  const Eigen::VectorXd& q = document_.posture();
  const Eigen::VectorXd weights = document_.jointLimitWeights();
  const double w0 = std::max(1e-12, document_.taskWeight(SceneTask::JointLimits));
  for (int i = 0; i < model.dof(); ++i) {
    const auto& limits = model.joints[i].limits;
    if (!limits)
      continue;
    const JointGauge gauge(model, q, i, view_);
    // Infinite sides are drawn a little way out, so a one-sided range still shows.
    const double span = model.joints[i].type == JointType::Revolute ? kPi : 0.5;
    const double lower = std::isfinite(limits->lower) ? limits->lower : q[i] - span;
    const double upper = std::isfinite(limits->upper) ? limits->upper : q[i] + span;
    const double tau = limits->buffer;
    // A revolute gauge is a true arc (one stroke, not a polyline: 20 joints' gauges must stay
    // well inside a frame), a prismatic one a straight bar.
    const bool revolute = model.joints[i].type == JointType::Revolute;
    const double radius = JointGauge::kArcRadius;
    const QRectF circle(gauge.centre() - QPointF(radius, radius), QSizeF(2 * radius, 2 * radius));
    const auto stroke = [&](double from, double to) {
      if (!revolute) {
        p_.drawLine(gauge.point(from), gauge.point(to));
        return;
      }
      constexpr double kSixteenthDegrees = 16.0 * 180.0 / kPi;
      p_.drawArc(circle,
                 static_cast<int>(std::lround((gauge.baseAngle() + from) * kSixteenthDegrees)),
                 static_cast<int>(std::lround((to - from) * kSixteenthDegrees)));
    };
    // A joint past one of its limits shows its whole range in red until it is back inside.
    const bool outside = q[i] < limits->lower || q[i] > limits->upper;
    p_.setBrush(Qt::NoBrush);
    p_.setPen(QPen(outside ? style::kVermillion : style::kGreen, 3.0, Qt::SolidLine, Qt::FlatCap));
    stroke(lower, upper);
    // Buffer zones (Eq. 2.74), coloured by the joint's current weight w_i / W_0.
    const QColor zone = blend(style::kBuffer, style::kVermillion, weights[i] / w0);
    p_.setPen(QPen(zone, 9.0, Qt::SolidLine, Qt::FlatCap));
    if (std::isfinite(limits->lower))
      stroke(lower, std::min(upper, lower + tau));
    if (std::isfinite(limits->upper))
      stroke(std::max(lower, upper - tau), upper);
    // Current value.
    p_.setPen(QPen(outside ? style::kVermillion : style::kBlack, 2.0));
    p_.setBrush(outside ? style::kVermillion : style::kBlack);
    p_.drawEllipse(gauge.point(q[i]), 3.5, 3.5);
    // Handles: limits as squares, buffer edges as circles.
    const auto handle = [&](CanvasHandle::Kind kind, double value, bool square) {
      const bool isHovered = hovered.kind == kind && hovered.index == i;
      const double r = sizes_.handle * (isHovered ? 1.4 : 1.0);
      const QPointF c = gauge.point(value);
      p_.setPen(QPen(style::kBlack, 1.5));
      p_.setBrush(isHovered ? style::kOrange : QColor(255, 255, 255));
      if (square)
        p_.drawRect(QRectF(c.x() - r, c.y() - r, 2 * r, 2 * r));
      else
        p_.drawEllipse(c, r, r);
    };
    // Buffer circles first, limit squares on top: where they overlap (a narrow buffer) the
    // square is what a press grabs (pickHandle), so it is also what shows.
    if (std::isfinite(limits->lower))
      handle(CanvasHandle::Kind::BufferLower, lower + tau, false);
    if (std::isfinite(limits->upper))
      handle(CanvasHandle::Kind::BufferUpper, upper - tau, false);
    if (std::isfinite(limits->lower))
      handle(CanvasHandle::Kind::LimitLower, lower, true);
    if (std::isfinite(limits->upper))
      handle(CanvasHandle::Kind::LimitUpper, upper, true);
  }
}

void CanvasPainter::drawArm() {
  const ArmModel& model = document_.model();
  const Eigen::VectorXd& q = document_.posture();
  const Eigen::Matrix2Xd points = framePoints(model, q);
  const CollisionReport& report = document_.collisions();
  std::vector<bool> touching(model.dof(), false);
  for (const LinkObstacleContact& pair : report.pairs)
    if (pair.overlapping && pair.link >= 0 && pair.link < model.dof())
      touching[pair.link] = true;

  // Base: a hatched ground block under the origin.
  const QPointF base = view_.toPixels(points.col(0));
  p_.setPen(QPen(style::kBlack, 2.0));
  p_.setBrush(QBrush(QColor(120, 120, 120), Qt::BDiagPattern));
  p_.drawRect(QRectF(base.x() - 22, base.y() + 6, 44, 14));
  p_.drawLine(QPointF(base.x() - 26, base.y() + 6), QPointF(base.x() + 26, base.y() + 6));

  // Links: at least `link` pixels wide, or their true 2 cm thickness when zoomed in.
  const double width = std::max(sizes_.link, view_.toPixels(SceneDocument::kLinkThickness));
  for (int i = 0; i < model.dof(); ++i) {
    const QPointF a = view_.toPixels(points.col(i));
    const QPointF b = view_.toPixels(points.col(i + 1));
    const QColor colour = touching[i] ? style::kVermillion : style::kBlue;
    if (model.joints[i].type == JointType::Prismatic) {
      // A prismatic link: a hollow rail (the sleeve) with the sliding rod inside.
      p_.setPen(QPen(colour, width + 6, Qt::SolidLine, Qt::FlatCap));
      p_.drawLine(a, b);
      p_.setPen(QPen(QColor(255, 255, 255), width, Qt::SolidLine, Qt::FlatCap));
      p_.drawLine(a, b);
      p_.setPen(QPen(colour, 3.0, Qt::SolidLine, Qt::FlatCap));
      p_.drawLine(a, b);
    } else {
      p_.setPen(QPen(colour, width, Qt::SolidLine, Qt::RoundCap));
      p_.drawLine(a, b);
    }
  }
  // Joints: circles for revolute, squares (slider blocks) for prismatic.
  const double r = sizes_.joint;
  for (int i = 0; i < model.dof(); ++i) {
    const QPointF c = view_.toPixels(points.col(i));
    p_.setPen(QPen(style::kBlack, 2.5));
    p_.setBrush(QColor(255, 255, 255));
    if (model.joints[i].type == JointType::Prismatic) {
      p_.drawRect(QRectF(c.x() - 1.2 * r, c.y() - 1.2 * r, 2.4 * r, 2.4 * r));
      p_.drawLine(c + QPointF(-0.6 * r, 0), c + QPointF(0.6 * r, 0));
    } else {
      p_.drawEllipse(c, r, r);
    }
  }
  // End-effector: a filled dot with a ring.
  const QPointF tip = view_.toPixels(points.col(model.dof()));
  p_.setPen(QPen(style::kBlack, 2.5));
  p_.setBrush(style::kBlack);
  p_.drawEllipse(tip, 0.6 * r, 0.6 * r);
  p_.setBrush(Qt::NoBrush);
  p_.drawEllipse(tip, 1.3 * r, 1.3 * r);
}

void CanvasPainter::drawCycleGhosts(const std::vector<Eigen::VectorXd>& postures) {
  // Faint: the lesson is in how far apart they are, not in the arms themselves.
  const ArmModel& model = document_.model();
  p_.setBrush(Qt::NoBrush);
  p_.setPen(QPen(QColor(120, 120, 120, 110), 0.4 * sizes_.link, Qt::SolidLine, Qt::RoundCap,
                 Qt::RoundJoin));
  for (const Eigen::VectorXd& q : postures) {
    if (q.size() != model.dof() || !q.allFinite())
      continue;
    const Eigen::Matrix2Xd points = framePoints(model, q);
    QPolygonF arm;
    for (int k = 0; k < points.cols(); ++k)
      arm << view_.toPixels(points.col(k));
    p_.drawPolyline(arm);
  }
}

void CanvasPainter::drawGhosts() {
  const ArmModel& model = document_.model();
  int index = 0;
  for (const GhostArm& ghost : document_.ghosts()) {
    const QColor colour = style::ghostColour(index);
    const Qt::PenStyle line = style::ghostLine(index);
    ++index;
    if (ghost.posture.size() != model.dof() || !ghost.posture.allFinite())
      continue;
    const Eigen::Matrix2Xd points = framePoints(model, ghost.posture);
    QPainterPath path;
    path.moveTo(view_.toPixels(points.col(0)));
    for (int k = 1; k < points.cols(); ++k)
      path.lineTo(view_.toPixels(points.col(k)));
    p_.setBrush(Qt::NoBrush);
    p_.setPen(QPen(colour, 0.6 * sizes_.link, line, Qt::RoundCap, Qt::RoundJoin));
    p_.drawPath(path);
    p_.setPen(QPen(colour.darker(130), 2.0));
    p_.setBrush(QColor(255, 255, 255));
    for (int k = 1; k < points.cols() - 1; ++k)
      p_.drawEllipse(view_.toPixels(points.col(k)), 4.0, 4.0);
    const QPointF tip = view_.toPixels(points.col(points.cols() - 1));
    p_.setBrush(colour);
    p_.drawEllipse(tip, 5.0, 5.0);
    drawLabel(tip + QPointF(10, 16 + 16 * index), QString::fromStdString(ghost.label),
              colour.darker(150));
  }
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

void CanvasPainter::drawJointRates() {
  const LiveStepResult& step = document_.lastStep();
  Eigen::VectorXd rates;
  if (document_.mode() == RunMode::Trajectory && document_.trajectory())
    rates = document_.trajectory()->history.jointRates().col(document_.cursor());
  else
    rates = step.jointRates;
  drawJointArrows(rates, style::kPurple, "dq%1/dt = %2 %3", 30.0);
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
  for (int i = 0; i < model.dof(); ++i) {
    const bool prismatic = model.joints[i].type == JointType::Prismatic;
    labels_->avoidSegment(view_.toPixels(points.col(i)), view_.toPixels(points.col(i + 1)),
                          0.5 * (prismatic ? width + 6 : width) + kSpare);
    // A prismatic joint is a square of side 2.4 r: the disc around it.
    labels_->avoidDisc(view_.toPixels(points.col(i)),
                       (prismatic ? 1.7 : 1.0) * sizes_.joint + 1.25 + kSpare);
  }
  labels_->avoidDisc(view_.toPixels(points.col(model.dof())), 1.3 * sizes_.joint + 1.25 + kSpare);
  if (!legendBox_.isEmpty())
    labels_->avoidRect(legendBox_);
  return *labels_;
}

void CanvasPainter::drawJointArrows(const Eigen::VectorXd& rates, const QColor& colour,
                                    const char* labelFormat, double radius) {
  const ArmModel& model = document_.model();
  if (rates.size() != model.dof() || !rates.allFinite())
    return;
  const Eigen::VectorXd& q = document_.posture();
  const Eigen::Matrix2Xd points = framePoints(model, q);
  LabelPlacer& labels = labelPlacer();
  // The arrows first, each kept clear of the labels: a label placed later must not hide one.
  struct Pending {
    QPointF joint;
    QString text;
    double preferred;
  };
  std::vector<Pending> pending;
  for (int i = 0; i < model.dof(); ++i) {
    const double rate = rates[i];
    if (std::abs(rate) < 1e-4)
      continue;
    const QPointF joint = view_.toPixels(points.col(i));
    const double base = i == 0 ? 0.0 : linkAngle(model, q, i - 1);
    const QString unit = model.joints[i].type == JointType::Revolute ? "rad/s" : "m/s";
    const QString label = QString(labelFormat).arg(i + 1).arg(rate, 0, 'f', 4).arg(unit);
    // The label goes on the joint's free side: between its links, where the widest angle is.
    std::vector<QPointF> links;
    links.push_back(i == 0 ? QPointF(0, 1) : view_.toPixels(points.col(i - 1)) - joint);
    links.push_back(view_.toPixels(points.col(i + 1)) - joint);
    if (model.joints[i].type == JointType::Revolute) {
      // An arc around the joint, from the link's direction, sweeping 0.5 rad per rad/s.
      const double start = linkAngle(model, q, i);
      const double sweep = std::clamp(0.5 * rate, -2.5, 2.5);
      QPainterPath arc;
      const int segments = 24;
      QPointF last, beforeLast;
      for (int s = 0; s <= segments; ++s) {
        const double a = start + sweep * s / segments;
        const QPointF point = joint + QPointF(radius * std::cos(a), -radius * std::sin(a));
        if (s == 0)
          arc.moveTo(point);
        else
          arc.lineTo(point);
        beforeLast = last;
        last = point;
      }
      p_.setBrush(Qt::NoBrush);
      p_.setPen(QPen(colour, 3.0, Qt::SolidLine, Qt::RoundCap));
      p_.drawPath(arc);
      drawArrow(beforeLast, last, colour, 3.0);
      labels.avoidDisc(joint, radius + 4.0);
    } else {
      const Eigen::Vector2d along(std::cos(base), std::sin(base));
      const QPointF from = view_.toPixels(points.col(i + 1));
      const QPointF to =
          from + QPointF(along.x(), -along.y()) * std::clamp(40.0 * rate, -80.0, 80.0);
      drawArrow(from, to, colour, 3.0);
      labels.avoidSegment(from, to, 6.0);
      links.push_back(to - joint);
    }
    pending.push_back({joint, label, freeSideAngle(links)});
  }
  const QFontMetricsF metrics(p_.font());
  for (const Pending& entry : pending) {
    const QSizeF size(metrics.horizontalAdvance(entry.text) + 6, metrics.height() + 4);
    const QRectF box = labels.place(entry.joint, size, entry.preferred, 6.0);
    placedLabels_.push_back(box);
    drawLabelIn(box, entry.text, colour.darker(160));
  }
}

void CanvasPainter::drawManipulability() {
  // The velocity ellipse {J_e q-dot : |q-dot| = 1}: semi-axes sigma_i along u_i (Eq. 2.16),
  // drawn kRateArrowScale metres per m/s like the x-dot arrow. It flattens at a singularity.
  const ArmModel& model = document_.model();
  const Eigen::MatrixXd jacobian =
      endEffectorJacobian(model, document_.posture(), TaskSpace::Position);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullU);
  const Eigen::Vector2d sigma = svd.singularValues().head<2>();
  const Eigen::Matrix2d u = svd.matrixU();
  const Eigen::Vector2d centre = document_.endEffector().head<2>();
  QPainterPath ellipse;
  const int segments = 72;
  for (int s = 0; s <= segments; ++s) {
    const double a = 2.0 * kPi * s / segments;
    const Eigen::Vector2d point =
        centre + ArmCanvas::kRateArrowScale *
                     (sigma[0] * std::cos(a) * u.col(0) + sigma[1] * std::sin(a) * u.col(1));
    if (s == 0)
      ellipse.moveTo(view_.toPixels(point));
    else
      ellipse.lineTo(view_.toPixels(point));
  }
  QColor fill = style::kGreen;
  fill.setAlpha(35);
  p_.setBrush(fill);
  p_.setPen(QPen(style::kGreen.darker(120), 2.0, Qt::DashLine));
  p_.drawPath(ellipse);
  drawLabel(
      view_.toPixels(centre + ArmCanvas::kRateArrowScale * sigma[0] * u.col(0)) + QPointF(6, -6),
      QString("σ = %1, %2").arg(sigma[0], 0, 'f', 3).arg(sigma[1], 0, 'f', 3),
      style::kGreen.darker(170));
}

void CanvasPainter::drawNullSpace() {
  // One unit null-space direction of J_e (the last right singular vector): the joint motion
  // that leaves the end-effector where it is, the self-motion of Sec. 2.2.1.
  const ArmModel& model = document_.model();
  const Eigen::MatrixXd jacobian =
      endEffectorJacobian(model, document_.posture(), TaskSpace::Position);
  if (jacobian.cols() <= jacobian.rows())
    return;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullV);
  Eigen::VectorXd direction = svd.matrixV().col(jacobian.cols() - 1);
  // A consistent sign from frame to frame: the largest entry positive.
  Eigen::Index largest = 0;
  direction.cwiseAbs().maxCoeff(&largest);
  if (direction[largest] < 0.0)
    direction = -direction;
  drawJointArrows(direction, style::kGreen, "n%1 = %2 %3", 44.0);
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

void CanvasPainter::drawTaskRate(bool hovered) {
  const Eigen::Vector2d tip = document_.endEffector().head<2>();
  const Eigen::Vector2d rate = document_.taskRate().head<2>();
  const QPointF from = view_.toPixels(tip);
  const QPointF to = view_.toPixels(tip + ArmCanvas::kRateArrowScale * rate);
  drawArrow(from, to, style::kBlack, 4.0);
  // What the method achieved, J_e q-dot, dashed over the demand: they differ when the method
  // trades accuracy for bounded rates (damped least squares, configuration control).
  const Resolution& resolution = document_.lastStep().rates.resolution;
  if (document_.lastStep().ok() && resolution.taskError.size() >= 2) {
    const Eigen::Vector2d achieved = rate + resolution.taskError.head<2>();
    const QPointF reached = view_.toPixels(tip + ArmCanvas::kRateArrowScale * achieved);
    p_.setPen(QPen(style::kGreen, 3.0, Qt::DashLine, Qt::RoundCap));
    p_.drawLine(from, reached);
  }
  p_.setPen(QPen(style::kBlack, 2.0));
  p_.setBrush(hovered ? style::kOrange : QColor(255, 255, 255));
  p_.drawEllipse(to, hovered ? 9.0 : 7.0, hovered ? 9.0 : 7.0);
  // Its value up and right of the tip, or wherever it covers neither the arm nor the legend.
  const QString label =
      QString("ẋ = (%1, %2) m/s").arg(rate.x(), 0, 'f', 3).arg(rate.y(), 0, 'f', 3);
  const QFontMetricsF metrics(p_.font());
  const QSizeF size(metrics.horizontalAdvance(label) + 6, metrics.height() + 4);
  drawLabelIn(labelPlacer().place(to, size, -0.25 * kPi, 8.0), label, style::kBlack);
}

QFont CanvasPainter::canvasFont(const QFont& base, const style::Sizes& sizes) {
  QFont font = base;
  font.setPixelSize(static_cast<int>(sizes.font));
  return font;
}

QRectF CanvasPainter::legendRect(RunMode mode, const QFont& font, QSize viewport, Qt::Corner corner,
                                 const WorkspaceOverlay* workspace) {
  const std::vector<LegendEntry> entries = legendEntries(mode, workspace);
  const QFontMetricsF metrics(font);
  double widest = 0;
  for (const LegendEntry& entry : entries)
    widest = std::max(widest, metrics.horizontalAdvance(entry.text));
  const QSizeF size(widest + 46, (metrics.height() + 4) * static_cast<double>(entries.size()) + 10);
  const bool left = corner == Qt::TopLeftCorner || corner == Qt::BottomLeftCorner;
  const bool top = corner == Qt::TopLeftCorner || corner == Qt::TopRightCorner;
  const double x = left ? kLegendMargin : viewport.width() - size.width() - kLegendMargin;
  // At the bottom left the scale bar has the corner: the legend sits above it.
  const double bottom = viewport.height() - kLegendMargin - (left ? kScaleBarHeight : 0.0);
  const double y = top ? kLegendMargin : bottom - size.height();
  return QRectF(QPointF(x, y), size);
}

void CanvasPainter::drawLegend(Qt::Corner corner) {
  drawLegendIn(legendRect(document_.mode(), p_.font(), viewport_, corner));
}

void CanvasPainter::drawLegendIn(const QRectF& box, const WorkspaceOverlay* workspace) {
  const std::vector<LegendEntry> entries = legendEntries(document_.mode(), workspace);
  const QFontMetricsF metrics(p_.font());
  const double lineHeight = metrics.height() + 4;
  p_.setPen(QPen(QColor(200, 200, 200), 1.0));
  p_.setBrush(QColor(255, 255, 255, 225));
  p_.drawRoundedRect(box, 6, 6);
  double y = box.top() + 5 + lineHeight / 2;
  for (const LegendEntry& entry : entries) {
    if (entry.swatch.style() == Qt::NoBrush) {
      p_.setPen(QPen(entry.colour, 4.0, entry.style, Qt::FlatCap));
      p_.drawLine(QPointF(box.left() + 8, y), QPointF(box.left() + 32, y));
    } else {
      p_.setPen(QPen(QColor(170, 170, 170), 1.0));
      p_.setBrush(entry.swatch);
      p_.drawRect(QRectF(box.left() + 8, y - 0.3 * lineHeight, 24, 0.6 * lineHeight));
    }
    p_.setPen(style::kBlack);
    p_.drawText(QPointF(box.left() + 38, y + metrics.ascent() / 2 - 2), entry.text);
    y += lineHeight;
  }
}

QRectF CanvasPainter::bannerRect(const QString& text, const QFont& font, QSize viewport,
                                 const std::vector<QRectF>& keepOut,
                                 const std::vector<QPointF>& links,
                                 const std::vector<QPointF>& marks) {
  const QFontMetricsF metrics(font);
  const double w = viewport.width();
  // The box of `text` wrapped within the span [left, right], centred in it, at the top or the
  // bottom of the viewport.
  const auto boxIn = [&](double left, double right, bool top) {
    const double maxWidth = std::max(120.0, std::min(0.7 * w, right - left) - 2 * kBannerPadding);
    const QRectF textBox =
        metrics.boundingRect(QRectF(0, 0, maxWidth, 1e6), Qt::TextWordWrap | Qt::AlignLeft, text);
    const double height =
        std::min(textBox.height(), kBannerMaxLines * metrics.lineSpacing()) + 2 * kBannerPadding;
    const double width = textBox.width() + 2 * kBannerPadding;
    const double y = top ? kLegendMargin : viewport.height() - kLegendMargin - height;
    return QRectF(0.5 * (left + right - width), y, width, height);
  };
  // The whole width, and the room either side of each thing the banner must not cover.
  std::vector<std::pair<double, double>> spans = {{kLegendMargin, w - kLegendMargin}};
  for (const QRectF& out : keepOut) {
    spans.emplace_back(kLegendMargin, out.left() - kLegendMargin);
    spans.emplace_back(out.right() + kLegendMargin, w - kLegendMargin);
  }
  // The first place that covers nothing it must not and hides least of the arm, the tip and
  // the target (a mark counts as much as a length of link); the top comes first.
  QRectF best;
  double bestCost = std::numeric_limits<double>::infinity();
  for (bool top : {true, false}) {
    for (const auto& [left, right] : spans) {
      if (right - left < kBannerNarrowest)
        continue;
      const QRectF box = boxIn(left, right, top);
      double cost = 0.0;
      for (const QRectF& out : keepOut)
        if (box.intersects(out))
          cost += 1000.0;
      const QRectF reach =
          box.adjusted(-kBannerPadding, -kBannerPadding, kBannerPadding, kBannerPadding);
      for (const QPointF& point : links)
        if (reach.contains(point))
          cost += 1.0;
      for (const QPointF& point : marks)
        if (reach.contains(point))
          cost += kBannerMarkCost;
      if (cost < bestCost) {
        bestCost = cost;
        best = box;
      }
    }
  }
  return best;
}

QRectF CanvasPainter::scaleBarRect(const ViewTransform& view, QSize viewport) {
  const double px = view.toPixels(niceStep(view.toWorld(120.0)));
  return QRectF(14, viewport.height() - 52, px + 12, 36);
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
  const QRectF inside =
      box.adjusted(kBannerPadding, kBannerPadding, -kBannerPadding, -kBannerPadding);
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

}  // namespace redlab::gui
