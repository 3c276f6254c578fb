#include "canvas/canvas_handles.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include "canvas/path_handles.h"
#include "canvas/view_transform.h"
#include "controls/joint_gauge.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::gui {
namespace {

constexpr double kOffScreen = std::numeric_limits<double>::infinity();

double pixelDistance(const QPointF& a, const QPointF& b) {
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}

// Distance from p to the segment ab, in pixels.
double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b) {
  const QPointF ab = b - a;
  const double length2 = ab.x() * ab.x() + ab.y() * ab.y();
  double t = length2 > 0 ? ((p.x() - a.x()) * ab.x() + (p.y() - a.y()) * ab.y()) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return pixelDistance(p, a + t * ab);
}

QString jointUnit(const ArmModel& model, int joint) {
  return model.joints[joint].type == JointType::Revolute ? QString("rad") : QString("m");
}

}  // namespace

HandleList buildCanvasHandles(const HandleContext& context, bool poseMode, bool armEditing) {
  const SceneDocument& document = context.document;
  const ArmModel& model = document.model();
  HandleList handles;
  if (armEditing)
    for (int link = model.dof() - 1; link >= 0; --link)
      handles.push_back(std::make_unique<LinkLengthHandle>(context, link));
  const TrajectoryPath& path = document.scenario().plan.path;
  if (document.mode() == RunMode::Trajectory) {
    // Before the target: a polyline's last point is where the target is drawn.
    for (int i = static_cast<int>(path.points.size()) - 1;
         path.type == PathType::Polyline && i >= 0; --i)
      handles.push_back(std::make_unique<PathVertexHandle>(context, i));
    if (path.type == PathType::Circle) {
      handles.push_back(std::make_unique<CircleCentreHandle>(context));
      handles.push_back(std::make_unique<CircleRadiusHandle>(context));
    }
  }
  // A planned polyline or circle ignores the target (its own points are the handles), so the
  // target is not offered there: dragging it would move a marker and change nothing.
  const bool pathOwnsTarget = document.mode() == RunMode::Trajectory && path.type != PathType::Line;
  if (document.mode() == RunMode::Rates)
    handles.push_back(std::make_unique<TaskRateHandle>(context));
  else if (!pathOwnsTarget)
    handles.push_back(std::make_unique<TargetHandle>(context));
  // Limit handles sit on small gauges: they come before the larger obstacle areas.
  using Side = JointLimitHandle::Side;
  for (int joint = 0; joint < model.dof(); ++joint) {
    if (!model.joints[joint].limits)
      continue;
    // Squares first: a press on a square that a circle overlaps grabs the square (the tie rule
    // of pickHandle).
    handles.push_back(std::make_unique<LimitSquareHandle>(context, joint, Side::Lower));
    handles.push_back(std::make_unique<LimitSquareHandle>(context, joint, Side::Upper));
    handles.push_back(std::make_unique<BufferCircleHandle>(context, joint, Side::Lower));
    handles.push_back(std::make_unique<BufferCircleHandle>(context, joint, Side::Upper));
  }
  if (poseMode)
    for (int link = model.dof() - 1; link >= 0; --link)
      handles.push_back(std::make_unique<LinkHandle>(context, link));
  // The last added obstacle is drawn on top, so it is the one a press grabs.
  for (int i = static_cast<int>(document.obstacles().size()) - 1; i >= 0; --i) {
    handles.push_back(std::make_unique<ObstacleRingHandle>(context, i));
    handles.push_back(std::make_unique<ObstacleBodyHandle>(context, i));
  }
  return handles;
}

std::unique_ptr<DragHandle> pickHandle(HandleList handles, const QPointF& pixel) {
  auto first = std::find_if(handles.begin(), handles.end(),
                            [&pixel](const auto& handle) { return handle->reaches(pixel); });
  if (first == handles.end())
    return nullptr;
  const int cluster = (*first)->cluster();
  auto picked = first;
  if (cluster != DragHandle::kNoCluster) {
    double nearest = (*first)->distance(pixel);
    for (auto it = std::next(first); it != handles.end(); ++it) {
      if ((*it)->cluster() != cluster)
        continue;
      const double distance = (*it)->distance(pixel);
      if (distance <= (*it)->reach() && distance < nearest) {
        nearest = distance;
        picked = it;
      }
    }
  }
  return std::move(*picked);
}

Eigen::Vector2d taskRateTip(const SceneDocument& document) {
  return document.endEffector().head<2>() + kRateArrowScale * document.taskRate().head<2>();
}

// ---- Target and x-dot --------------------------------------------------------------------

double TargetHandle::distance(const QPointF& pixel) const {
  return pixelDistance(pixel, view().toPixels(document().target().head<2>()));
}

void TargetHandle::press(const QPointF& pixel, CanvasRequests&) {
  // Keep the grab point under the mouse, so the target does not jump to the cursor.
  grabOffset_ = document().target().head<2>() - view().toWorld(pixel);
}

void TargetHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  requests.setTarget(view().toWorld(pixel) + grabOffset_);
}

QString TargetHandle::describe() const {
  return QString("  |  target x^d = (%1, %2) m: drag it")
      .arg(document().target()[0], 0, 'f', 4)
      .arg(document().target()[1], 0, 'f', 4);
}

double TaskRateHandle::distance(const QPointF& pixel) const {
  return pixelDistance(pixel, view().toPixels(taskRateTip(document())));
}

void TaskRateHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  requests.setTaskRate((view().toWorld(pixel) - document().endEffector().head<2>()) /
                       kRateArrowScale);
}

QString TaskRateHandle::describe() const {
  return QString("  |  desired end-effector velocity x-dot = (%1, %2) m/s: drag it")
      .arg(document().taskRate()[0], 0, 'f', 3)
      .arg(document().taskRate()[1], 0, 'f', 3);
}

// ---- Obstacles ---------------------------------------------------------------------------

const Obstacle* ObstacleHandle::obstacle() const {
  const auto& obstacles = document().obstacles();
  return index_ < static_cast<int>(obstacles.size()) ? &obstacles[index_] : nullptr;
}

std::pair<double, double> ObstacleHandle::distanceAndRing(const QPointF& pixel) const {
  const Obstacle* o = obstacle();
  if (o == nullptr)
    return {kOffScreen, 0.0};
  return {pixelDistance(pixel, view().toPixels(o->centre)), view().toPixels(o->radius)};
}

void ObstacleHandle::turnWheel(double notches, CanvasRequests& requests) {
  if (const Obstacle* o = obstacle())
    requests.setObstacleRadius(index_,
                               std::max(kMinRadius, o->radius * std::pow(kRadiusStep, notches)));
}

QString ObstacleHandle::describe() const {
  const Obstacle* o = obstacle();
  if (o == nullptr)
    return {};
  QString text = QString("  |  obstacle O%1 at (%2, %3) m, r_o = %4 m")
                     .arg(index_ + 1)
                     .arg(o->centre.x(), 0, 'f', 3)
                     .arg(o->centre.y(), 0, 'f', 3)
                     .arg(o->radius, 0, 'f', 3);
  const CollisionReport& collisions = document().collisions();
  for (const LinkObstacleContact& pair : collisions.pairs)
    if (pair.obstacle == index_ && pair.link == collisions.closestLink)
      text += QString(", clearance to link %1: %2 mm")
                  .arg(pair.link + 1)
                  .arg(1e3 * pair.clearance, 0, 'f', 1);
  return text + gestureHint();
}

double ObstacleBodyHandle::distance(const QPointF& pixel) const {
  const auto [fromCentre, ring] = distanceAndRing(pixel);
  return std::max(0.0, fromCentre - ring);
}

void ObstacleBodyHandle::press(const QPointF& pixel, CanvasRequests& requests) {
  const Obstacle* o = obstacle();
  if (o == nullptr)
    return;
  // Keep the grab point under the mouse, so the obstacle does not jump to the cursor.
  grabOffset_ = o->centre - view().toWorld(pixel);
  // A moving obstacle stops in the hand; a flick on release throws it again.
  if (o->velocity.squaredNorm() > 0.0)
    requests.setObstacleVelocity(index(), Eigen::Vector2d::Zero());
  clock_.start();
  trail_.clear();
}

void ObstacleBodyHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  const Eigen::Vector2d centre = view().toWorld(pixel) + grabOffset_;
  requests.moveObstacle(index(), centre);
  trail_.emplace_back(clock_.elapsed(), centre);
  if (trail_.size() > 8)
    trail_.erase(trail_.begin());
}

void ObstacleBodyHandle::release(CanvasRequests& requests) {
  // The velocity over the last 100 ms of the drag; a hand that stopped before letting go
  // (or moved too little) leaves the obstacle at rest.
  constexpr qint64 kWindowMs = 100;
  constexpr qint64 kShortestMs = 15;
  constexpr double kSlowest = 0.05;  // m/s
  if (trail_.size() < 2)
    return;
  const auto& last = trail_.back();
  auto first = trail_.begin();
  while (first + 1 != trail_.end() && last.first - first->first > kWindowMs)
    ++first;
  const qint64 span = last.first - first->first;
  if (span < kShortestMs || clock_.elapsed() - last.first > kWindowMs)
    return;
  const Eigen::Vector2d velocity = (last.second - first->second) / (1e-3 * span);
  if (velocity.norm() >= kSlowest && velocity.allFinite())
    requests.setObstacleVelocity(index(), velocity);
}

double ObstacleRingHandle::distance(const QPointF& pixel) const {
  const auto [fromCentre, ring] = distanceAndRing(pixel);
  return std::abs(fromCentre - ring);
}

void ObstacleRingHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  if (const Obstacle* o = obstacle())
    requests.setObstacleRadius(index(),
                               std::max(kMinRadius, (view().toWorld(pixel) - o->centre).norm()));
}

// ---- Joint limits ------------------------------------------------------------------------

double JointLimitHandle::distance(const QPointF& pixel) const {
  const auto& limits = document().model().joints[joint_].limits;
  if (!limits)
    return kOffScreen;
  const double at = value(*limits);
  if (!std::isfinite(at))
    return kOffScreen;
  const JointGauge gauge(document().model(), document().posture(), joint_, view());
  return shapeDistance(pixel, gauge.point(at));
}

QString JointLimitHandle::unit() const {
  return jointUnit(document().model(), joint_);
}

void JointLimitHandle::press(const QPointF&, CanvasRequests&) {
  if (const auto& limits = document().model().joints[joint_].limits)
    pressBuffer_ = limits->buffer;
  stopped_.clear();
}

void JointLimitHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  const auto& current = document().model().joints[joint_].limits;
  if (!current)
    return;
  JointLimits limits = *current;
  if (pressBuffer_)
    limits.buffer = *pressBuffer_;
  // Unwrap the angle near the edge being dragged, so it does not jump by 2 pi.
  double near = side_ == Side::Lower ? limits.lower : limits.upper;
  if (!std::isfinite(near))
    near = document().posture()[joint_];
  const JointGauge gauge(document().model(), document().posture(), joint_, view());
  stopped_ = apply(gauge.valueAt(pixel, near), limits);
  requests.setJointLimits(joint_, limits);
}

QString JointLimitHandle::describe() const {
  const ArmModel& model = document().model();
  const auto& limits = model.joints[joint_].limits;
  if (!limits)
    return {};
  QString text = QString("  |  joint %1: q_min = %2, q_max = %3 %4, buffer tau = %5, w = %6")
                     .arg(joint_ + 1)
                     .arg(limits->lower, 0, 'f', 3)
                     .arg(limits->upper, 0, 'f', 3)
                     .arg(unit())
                     .arg(limits->buffer, 0, 'f', 3)
                     .arg(document().jointLimitWeights()[joint_], 0, 'f', 2);
  if (!stopped_.isEmpty())
    text += "  |  " + stopped_;
  return text;
}

CanvasHandle LimitSquareHandle::id() const {
  return {side() == Side::Lower ? CanvasHandle::Kind::LimitLower : CanvasHandle::Kind::LimitUpper,
          joint()};
}

double LimitSquareHandle::value(const JointLimits& limits) const {
  return side() == Side::Lower ? limits.lower : limits.upper;
}

double LimitSquareHandle::shapeDistance(const QPointF& pixel, const QPointF& centre) const {
  const double dx = std::max(0.0, std::abs(pixel.x() - centre.x()) - kShapeSize);
  const double dy = std::max(0.0, std::abs(pixel.y() - centre.y()) - kShapeSize);
  return std::hypot(dx, dy);
}

QString LimitSquareHandle::apply(double value, JointLimits& limits) const {
  const QString gap = QString::number(kMinRange) + " " + unit();
  QString stopped;
  if (side() == Side::Lower) {
    // std::isfinite(limits.upper) is false for a one-sided limit: nothing to stop at.
    const double highest = limits.upper - kMinRange;
    limits.lower = std::isfinite(highest) ? std::min(value, highest) : value;
    if (value > highest)
      stopped = "q_min stops at q_max - " + gap + ": the range must stay open";
  } else {
    const double lowest = limits.lower + kMinRange;
    limits.upper = std::isfinite(lowest) ? std::max(value, lowest) : value;
    if (value < lowest)
      stopped = "q_max stops at q_min + " + gap + ": the range must stay open";
  }
  // Buffer zones wider than half the range would overlap (Eq. 2.74).
  if (limits.twoSided() && limits.buffer > 0.5 * limits.range()) {
    limits.buffer = 0.5 * limits.range();
    stopped += QString(stopped.isEmpty() ? "" : "; ") +
               "buffer narrows to half the range, so the two zones do not overlap";
  }
  return stopped;
}

CanvasHandle BufferCircleHandle::id() const {
  return {side() == Side::Lower ? CanvasHandle::Kind::BufferLower : CanvasHandle::Kind::BufferUpper,
          joint()};
}

double BufferCircleHandle::value(const JointLimits& limits) const {
  return side() == Side::Lower ? limits.lower + limits.buffer : limits.upper - limits.buffer;
}

double BufferCircleHandle::shapeDistance(const QPointF& pixel, const QPointF& centre) const {
  return std::max(0.0, pixelDistance(pixel, centre) - kShapeSize);
}

QString BufferCircleHandle::apply(double value, JointLimits& limits) const {
  const double edge = side() == Side::Lower ? limits.lower : limits.upper;
  if (!std::isfinite(edge))
    return {};  // No limit on this side, so no buffer to set.
  const double wanted = side() == Side::Lower ? value - edge : edge - value;
  if (!(wanted >= 0.0)) {
    limits.buffer = 0.0;
    return "buffer stops at 0: the circle cannot pass its limit";
  }
  // Buffer zones wider than half the range would overlap (Eq. 2.74).
  if (limits.twoSided() && wanted > 0.5 * limits.range()) {
    limits.buffer = 0.5 * limits.range();
    return "buffer stops at half the range: the two zones would overlap";
  }
  limits.buffer = wanted;
  return {};
}

// ---- Pose mode ---------------------------------------------------------------------------

double LinkHandle::distance(const QPointF& pixel) const {
  const Eigen::Matrix2Xd points = framePoints(document().model(), document().posture());
  return distanceToSegment(pixel, view().toPixels(points.col(link_)),
                           view().toPixels(points.col(link_ + 1)));
}

void LinkHandle::press(const QPointF&, CanvasRequests& requests) {
  requests.holdJoint(link_);
}

void LinkHandle::dragTo(const QPointF& pixel, CanvasRequests& requests) {
  const Eigen::VectorXd& q = document().posture();
  const JointGauge gauge(document().model(), q, link_, view());
  requests.setJointValue(link_, gauge.valueAt(pixel, q[link_]));
}

void LinkHandle::release(CanvasRequests& requests) {
  requests.releaseJoint();
}

QString LinkHandle::describe() const {
  return QString("  |  link %1, q%1 = %2 %3: drag to set the posture")
      .arg(link_ + 1)
      .arg(document().posture()[link_], 0, 'f', 4)
      .arg(jointUnit(document().model(), link_));
}

}  // namespace redlab::gui
