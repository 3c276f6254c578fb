#include "arm_canvas.h"

#include <QContextMenuEvent>
#include <QInputDialog>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenu>
#include <QMouseEvent>
#include <QPainter>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

#include "canvas_painter.h"
#include "joint_gauge.h"
#include "number_list.h"
#include "redlab/kinematics.h"
#include "scene_document.h"

namespace redlab::gui {
namespace {

// How close (pixels) the mouse must be to grab a handle.
constexpr double kGrabRadius = 12.0;
// The wheel over an obstacle scales its radius by this per notch.
constexpr double kRadiusStep = 1.06;
constexpr double kZoomStep = 1.15;
// Smallest radius a drag or the wheel can give an obstacle (m): its body (radius less the link
// thickness) must stay a disc.
constexpr double kMinObstacleRadius = 0.03;

double distance(const QPointF& a, const QPointF& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Distance from p to the segment ab, in pixels.
double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a;
  const double length2 = ab.x() * ab.x() + ab.y() * ab.y();
  double t = length2 > 0 ? ((p.x() - a.x()) * ab.x() + (p.y() - a.y()) * ab.y()) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return distance(p, a + t * ab);
}

bool isLimitHandle(CanvasHandle::Kind kind) {
  return kind == CanvasHandle::Kind::LimitLower || kind == CanvasHandle::Kind::LimitUpper ||
         kind == CanvasHandle::Kind::BufferLower || kind == CanvasHandle::Kind::BufferUpper;
}

}  // namespace

ArmCanvas::ArmCanvas(const SceneDocument& document, QWidget* parent)
    : QWidget(parent), document_(document) {
  setMouseTracking(true);
  setFocusPolicy(Qt::StrongFocus);
  setMinimumSize(320, 240);
  setAttribute(Qt::WA_OpaquePaintEvent);
  connect(&document_, &SceneDocument::frameChanged, this, qOverload<>(&QWidget::update));
  connect(&document_, &SceneDocument::sceneChanged, this, qOverload<>(&QWidget::update));
}

void ArmCanvas::setPoseMode(bool on) {
  poseMode_ = on;
  setCursor(on ? Qt::OpenHandCursor : Qt::ArrowCursor);
  update();
}

void ArmCanvas::setShowRates(bool on) {
  overlays_.rates = on;
  update();
}

void ArmCanvas::setShowManipulability(bool on) {
  overlays_.manipulability = on;
  update();
}

void ArmCanvas::setShowNullSpace(bool on) {
  overlays_.nullSpace = on;
  update();
}

void ArmCanvas::setPresentation(bool on) {
  presentation_ = on;
  update();
}

void ArmCanvas::fitToScene() {
  const ArmModel& model = document_.model();
  const Eigen::VectorXd& q = document_.posture();
  // The reach: the base, the current frame points, and a disc of the arm's fixed length.
  const double reach = std::max(0.2, model.totalLength());
  Eigen::Vector2d low = Eigen::Vector2d::Constant(-0.25 * reach);
  Eigen::Vector2d high = Eigen::Vector2d::Constant(reach);
  low.y() = -0.35 * reach;
  const Eigen::Matrix2Xd points = framePoints(model, q);
  for (int k = 0; k < points.cols(); ++k) {
    low = low.cwiseMin(points.col(k));
    high = high.cwiseMax(points.col(k));
  }
  const Eigen::Vector2d target = document_.target().head<2>();
  low = low.cwiseMin(target);
  high = high.cwiseMax(target);
  for (const Obstacle& obstacle : document_.obstacles()) {
    low = low.cwiseMin(obstacle.centre - Eigen::Vector2d::Constant(obstacle.radius));
    high = high.cwiseMax(obstacle.centre + Eigen::Vector2d::Constant(obstacle.radius));
  }
  const Eigen::Vector2d margin = 0.12 * (high - low);
  view_.fit(low - margin, high + margin, QSizeF(width(), height()));
  fitted_ = true;
  update();
}

QPointF ArmCanvas::targetPixel() const {
  return view_.toPixels(document_.target().head<2>());
}

QPointF ArmCanvas::taskRatePixel() const {
  const Eigen::Vector2d tip =
      document_.endEffector().head<2>() + kRateArrowScale * document_.taskRate().head<2>();
  return view_.toPixels(tip);
}

QPointF ArmCanvas::obstaclePixel(int index) const {
  return view_.toPixels(document_.obstacles().at(index).centre);
}

QPointF ArmCanvas::jointPixel(int joint) const {
  return view_.toPixels(framePoints(document_.model(), document_.posture()).col(joint));
}

std::optional<Eigen::Vector2d> ArmCanvas::limitHandlePosition(int joint,
                                                              CanvasHandle::Kind kind) const {
  const auto& limits = document_.model().joints[joint].limits;
  if (!limits)
    return std::nullopt;
  double value = 0.0;
  switch (kind) {
    case CanvasHandle::Kind::LimitLower:
      value = limits->lower;
      break;
    case CanvasHandle::Kind::LimitUpper:
      value = limits->upper;
      break;
    case CanvasHandle::Kind::BufferLower:
      value = limits->lower + limits->buffer;
      break;
    case CanvasHandle::Kind::BufferUpper:
      value = limits->upper - limits->buffer;
      break;
    default:
      return std::nullopt;
  }
  if (!std::isfinite(value))
    return std::nullopt;
  const JointGauge gauge(document_.model(), document_.posture(), joint, view_);
  return view_.toWorld(gauge.point(value));
}

CanvasHandle ArmCanvas::handleAt(const QPointF& pixel) const {
  if (document_.mode() == RunMode::Rates) {
    if (distance(pixel, taskRatePixel()) <= kGrabRadius + 4)
      return {CanvasHandle::Kind::TaskRate, -1};
  } else if (distance(pixel, targetPixel()) <= kGrabRadius + 4) {
    return {CanvasHandle::Kind::Target, -1};
  }
  const ArmModel& model = document_.model();
  // Limit handles sit on small gauges: test them before the larger obstacle areas.
  const CanvasHandle::Kind limitKinds[] = {
      CanvasHandle::Kind::BufferLower, CanvasHandle::Kind::BufferUpper,
      CanvasHandle::Kind::LimitLower, CanvasHandle::Kind::LimitUpper};
  for (int joint = 0; joint < model.dof(); ++joint)
    for (CanvasHandle::Kind kind : limitKinds)
      if (const auto world = limitHandlePosition(joint, kind))
        if (distance(pixel, view_.toPixels(*world)) <= kGrabRadius)
          return {kind, joint};
  if (poseMode_) {
    const Eigen::Matrix2Xd points = framePoints(model, document_.posture());
    for (int link = model.dof() - 1; link >= 0; --link)
      if (distanceToSegment(pixel, view_.toPixels(points.col(link)),
                            view_.toPixels(points.col(link + 1))) <= kGrabRadius)
        return {CanvasHandle::Kind::Link, link};
  }
  const auto& obstacles = document_.obstacles();
  for (int i = static_cast<int>(obstacles.size()) - 1; i >= 0; --i) {
    const double d = distance(pixel, obstaclePixel(i));
    const double ring = view_.toPixels(obstacles[i].radius);
    if (std::abs(d - ring) <= 6.0)
      return {CanvasHandle::Kind::ObstacleRadius, i};
    if (d < ring)
      return {CanvasHandle::Kind::ObstacleBody, i};
  }
  return {};
}

void ArmCanvas::paintEvent(QPaintEvent*) {
  QElapsedTimer clock;
  clock.start();
  if (!fitted_)
    fitToScene();
  QPainter painter(this);
  CanvasPainter(painter, view_, document_, style::sizes(presentation_), size())
      .drawAll(hovered_, overlays_);
  lastPaintMillis_ = 1e-6 * static_cast<double>(clock.nsecsElapsed());
}

void ArmCanvas::mousePressEvent(QMouseEvent* event) {
  lastMouse_ = event->localPos();
  if (event->button() == Qt::MiddleButton) {
    panning_ = true;
    return;
  }
  if (event->button() != Qt::LeftButton)
    return;
  dragged_ = handleAt(event->localPos());
  const Eigen::Vector2d world = view_.toWorld(event->localPos());
  if (dragged_.kind == CanvasHandle::Kind::None) {
    panning_ = true;
    setCursor(Qt::ClosedHandCursor);
    return;
  }
  // Keep the grab point under the mouse, so an obstacle does not jump to the cursor.
  if (dragged_.kind == CanvasHandle::Kind::ObstacleBody) {
    const Obstacle& obstacle = document_.obstacles()[dragged_.index];
    grabOffset_ = obstacle.centre - world;
    // A moving obstacle stops in the hand; a flick on release throws it again.
    if (obstacle.velocity.squaredNorm() > 0.0)
      emit obstacleVelocityRequested(dragged_.index, Eigen::Vector2d::Zero());
    dragClock_.start();
    dragTrail_.clear();
  } else if (dragged_.kind == CanvasHandle::Kind::Target)
    grabOffset_ = document_.target().head<2>() - world;
  else
    grabOffset_.setZero();
  emit dragStarted();
}

void ArmCanvas::mouseMoveEvent(QMouseEvent* event) {
  const QPointF pixel = event->localPos();
  if (panning_) {
    view_.pan(pixel - lastMouse_);
    lastMouse_ = pixel;
    update();
    return;
  }
  lastMouse_ = pixel;
  if (dragged_.kind != CanvasHandle::Kind::None) {
    dragTo(pixel);
    // The dragged value as it changes: students read the target or radius off the status line.
    emit hoverTextChanged(describe(dragged_, view_.toWorld(pixel)));
    return;
  }
  const CanvasHandle hovered = handleAt(pixel);
  if (!(hovered == hovered_)) {
    hovered_ = hovered;
    setCursor(hovered.kind == CanvasHandle::Kind::None
                  ? (poseMode_ ? Qt::OpenHandCursor : Qt::ArrowCursor)
                  : Qt::PointingHandCursor);
    update();
  }
  emit hoverTextChanged(describe(hovered, view_.toWorld(pixel)));
}

void ArmCanvas::mouseReleaseEvent(QMouseEvent* event) {
  if (panning_) {
    panning_ = false;
    setCursor(poseMode_ ? Qt::OpenHandCursor : Qt::ArrowCursor);
    return;
  }
  if (dragged_.kind != CanvasHandle::Kind::None) {
    dragTo(event->localPos());
    if (dragged_.kind == CanvasHandle::Kind::ObstacleBody)
      throwObstacle(dragged_.index);
    dragged_ = {};
    emit dragFinished();
  }
}

void ArmCanvas::throwObstacle(int index) {
  // The velocity over the last 100 ms of the drag; a hand that stopped before letting go
  // (or moved too little) leaves the obstacle at rest.
  constexpr qint64 kWindowMs = 100;
  constexpr qint64 kShortestMs = 15;
  constexpr double kSlowest = 0.05;  // m/s
  if (dragTrail_.size() < 2)
    return;
  const auto& last = dragTrail_.back();
  auto first = dragTrail_.begin();
  while (first + 1 != dragTrail_.end() && last.first - first->first > kWindowMs)
    ++first;
  const qint64 span = last.first - first->first;
  if (span < kShortestMs || dragClock_.elapsed() - last.first > kWindowMs)
    return;
  const Eigen::Vector2d velocity = (last.second - first->second) / (1e-3 * span);
  if (velocity.norm() >= kSlowest && velocity.allFinite())
    emit obstacleVelocityRequested(index, velocity);
}

void ArmCanvas::mouseDoubleClickEvent(QMouseEvent* event) {
  if (handleAt(event->localPos()).kind == CanvasHandle::Kind::None)
    fitToScene();
}

void ArmCanvas::dragTo(const QPointF& pixel) {
  const Eigen::Vector2d world = view_.toWorld(pixel);
  const int index = dragged_.index;
  switch (dragged_.kind) {
    case CanvasHandle::Kind::Target:
      emit targetDragRequested(world + grabOffset_);
      break;
    case CanvasHandle::Kind::TaskRate:
      emit taskRateRequested((world - document_.endEffector().head<2>()) / kRateArrowScale);
      break;
    case CanvasHandle::Kind::ObstacleBody:
      emit obstacleMoveRequested(index, world + grabOffset_);
      dragTrail_.emplace_back(dragClock_.elapsed(), world + grabOffset_);
      if (dragTrail_.size() > 8)
        dragTrail_.erase(dragTrail_.begin());
      break;
    case CanvasHandle::Kind::ObstacleRadius: {
      const double radius = (world - document_.obstacles()[index].centre).norm();
      emit obstacleRadiusRequested(index, std::max(kMinObstacleRadius, radius));
      break;
    }
    case CanvasHandle::Kind::Link: {
      // Pose mode: turn (or slide) joint `index` so that its link points at the mouse.
      Eigen::VectorXd q = document_.posture();
      const JointGauge gauge(document_.model(), q, index, view_);
      q[index] = gauge.valueAt(pixel, q[index]);
      emit postureRequested(q);
      break;
    }
    default:
      if (isLimitHandle(dragged_.kind)) {
        JointLimits limits = *document_.model().joints[index].limits;
        const double value = limitValueAt(index, world);
        switch (dragged_.kind) {
          case CanvasHandle::Kind::LimitLower:
            limits.lower = std::min(value, limits.upper);
            break;
          case CanvasHandle::Kind::LimitUpper:
            limits.upper = std::max(value, limits.lower);
            break;
          case CanvasHandle::Kind::BufferLower:
            limits.buffer = std::max(0.0, value - limits.lower);
            break;
          case CanvasHandle::Kind::BufferUpper:
            limits.buffer = std::max(0.0, limits.upper - value);
            break;
          default:
            break;
        }
        // A buffer wider than half the range would make the two zones overlap.
        if (limits.twoSided())
          limits.buffer = std::min(limits.buffer, 0.5 * limits.range());
        emit jointLimitsRequested(index, limits);
      }
      break;
  }
}

double ArmCanvas::limitValueAt(int joint, const Eigen::Vector2d& world) const {
  const JointGauge gauge(document_.model(), document_.posture(), joint, view_);
  const JointLimits& limits = *document_.model().joints[joint].limits;
  // Unwrap the angle near the edge being dragged, so it does not jump by 2 pi.
  const bool lowerSide = dragged_.kind == CanvasHandle::Kind::LimitLower ||
                         dragged_.kind == CanvasHandle::Kind::BufferLower;
  double near = lowerSide ? limits.lower : limits.upper;
  if (!std::isfinite(near))
    near = document_.posture()[joint];
  return gauge.valueAt(view_.toPixels(world), near);
}

void ArmCanvas::wheelEvent(QWheelEvent* event) {
  const double notches = event->angleDelta().y() / 120.0;
  if (notches == 0.0)
    return;
  const CanvasHandle handle = handleAt(event->position());
  if (handle.kind == CanvasHandle::Kind::ObstacleBody ||
      handle.kind == CanvasHandle::Kind::ObstacleRadius) {
    const double radius = document_.obstacles()[handle.index].radius;
    emit dragStarted();
    emit obstacleRadiusRequested(
        handle.index, std::max(kMinObstacleRadius, radius * std::pow(kRadiusStep, notches)));
    emit dragFinished();
    return;
  }
  view_.zoom(std::pow(kZoomStep, notches), event->position());
  update();
}

void ArmCanvas::keyPressEvent(QKeyEvent* event) {
  if (event->key() == Qt::Key_F) {
    fitToScene();
    return;
  }
  QWidget::keyPressEvent(event);
}

void ArmCanvas::contextMenuEvent(QContextMenuEvent* event) {
  const CanvasHandle handle = handleAt(event->pos());
  const Eigen::Vector2d world = view_.toWorld(event->pos());
  QMenu menu(this);
  if (handle.kind == CanvasHandle::Kind::ObstacleBody ||
      handle.kind == CanvasHandle::Kind::ObstacleRadius) {
    const int index = handle.index;
    menu.addAction(QString("Remove obstacle O%1").arg(index + 1),
                   [this, index] { emit removeObstacleRequested(index); });
    const Eigen::Vector2d velocity = document_.obstacles()[index].velocity;
    menu.addAction(QString("Set velocity of O%1…").arg(index + 1), [this, index, velocity] {
      bool ok = false;
      const QString text = QInputDialog::getText(
          this, "Obstacle velocity",
          QString("Velocity of O%1, x-dot_o = (vx, vy) in m/s (it enters Eq. 2.106):")
              .arg(index + 1),
          QLineEdit::Normal, formatNumberList(velocity), &ok);
      if (!ok)
        return;
      const NumberListParse parsed = parseNumberList(text, 2, false, /*anySign=*/true);
      if (parsed.problem.isEmpty())
        emit obstacleVelocityRequested(index, Eigen::Vector2d(parsed.values[0], parsed.values[1]));
      else
        emit hoverTextChanged("Obstacle velocity refused: " + parsed.problem);
    });
    if (velocity.squaredNorm() > 0.0)
      menu.addAction(QString("Stop O%1").arg(index + 1), [this, index] {
        emit obstacleVelocityRequested(index, Eigen::Vector2d::Zero());
      });
  } else {
    menu.addAction("Add obstacle here", [this, world] { emit addObstacleRequested(world); });
  }
  menu.addAction("Move target here", [this, world] { emit targetDragRequested(world); });
  menu.addSeparator();
  menu.addAction("Fit to scene\tF", [this] { fitToScene(); });
  menu.exec(event->globalPos());
}

void ArmCanvas::resizeEvent(QResizeEvent*) {
  if (!fitted_)
    return;
  fitToScene();
}

QString ArmCanvas::describe(const CanvasHandle& handle, const Eigen::Vector2d& world) const {
  QString text = QString("x = %1 m, y = %2 m").arg(world.x(), 0, 'f', 3).arg(world.y(), 0, 'f', 3);
  const ArmModel& model = document_.model();
  const auto unit = [&](int joint) {
    return model.joints[joint].type == JointType::Revolute ? QString("rad") : QString("m");
  };
  switch (handle.kind) {
    case CanvasHandle::Kind::Target:
      text += QString("  |  target x^d = (%1, %2) m: drag it")
                  .arg(document_.target()[0], 0, 'f', 4)
                  .arg(document_.target()[1], 0, 'f', 4);
      break;
    case CanvasHandle::Kind::ObstacleBody:
    case CanvasHandle::Kind::ObstacleRadius: {
      const Obstacle& obstacle = document_.obstacles()[handle.index];
      text += QString("  |  obstacle O%1 at (%2, %3) m, r_o = %4 m")
                  .arg(handle.index + 1)
                  .arg(obstacle.centre.x(), 0, 'f', 3)
                  .arg(obstacle.centre.y(), 0, 'f', 3)
                  .arg(obstacle.radius, 0, 'f', 3);
      for (const LinkObstacleContact& pair : document_.collisions().pairs)
        if (pair.obstacle == handle.index && pair.link == document_.collisions().closestLink)
          text += QString(", clearance to link %1: %2 mm")
                      .arg(pair.link + 1)
                      .arg(1e3 * pair.clearance, 0, 'f', 1);
      text += handle.kind == CanvasHandle::Kind::ObstacleRadius ? "  (drag: radius)"
                                                                : "  (drag: move; wheel: radius)";
      break;
    }
    case CanvasHandle::Kind::LimitLower:
    case CanvasHandle::Kind::LimitUpper:
    case CanvasHandle::Kind::BufferLower:
    case CanvasHandle::Kind::BufferUpper: {
      const JointLimits& limits = *model.joints[handle.index].limits;
      text += QString("  |  joint %1: q_min = %2, q_max = %3 %4, buffer tau = %5, w = %6")
                  .arg(handle.index + 1)
                  .arg(limits.lower, 0, 'f', 3)
                  .arg(limits.upper, 0, 'f', 3)
                  .arg(unit(handle.index))
                  .arg(limits.buffer, 0, 'f', 3)
                  .arg(document_.jointLimitWeights()[handle.index], 0, 'f', 2);
      break;
    }
    case CanvasHandle::Kind::TaskRate:
      text += QString("  |  desired end-effector velocity x-dot = (%1, %2) m/s: drag it")
                  .arg(document_.taskRate()[0], 0, 'f', 3)
                  .arg(document_.taskRate()[1], 0, 'f', 3);
      break;
    case CanvasHandle::Kind::Link:
      text += QString("  |  link %1, q%1 = %2 %3: drag to set the posture")
                  .arg(handle.index + 1)
                  .arg(document_.posture()[handle.index], 0, 'f', 4)
                  .arg(unit(handle.index));
      break;
    case CanvasHandle::Kind::None:
      break;
  }
  return text;
}

}  // namespace redlab::gui
