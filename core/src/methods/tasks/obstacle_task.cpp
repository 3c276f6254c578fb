#include "redlab/methods/tasks/obstacle_task.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "kinematics/kinematics_detail.h"
#include "redlab/environment/broad_phase.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab {

namespace {

// Frame points and link directions of the whole chain: column i holds x_i, y_i and the cosine
// and sine of link i's angle (column n: the tip). The task needs them for every guarded link
// at every step; up to kStackFrames columns live on the stack, so that costs no allocation.
constexpr int kStackFrames = 65;
using StackFrames = Eigen::Matrix<double, 4, Eigen::Dynamic, Eigen::ColMajor, 4, kStackFrames>;
using FramesRef = Eigen::Ref<const Eigen::Matrix4Xd>;

template <typename Frames>
void fillFrames(const ArmModel& model, const Eigen::VectorXd& q, Frames& frames) {
  frames.resize(4, model.dof() + 1);
  detail::walkChain(model, q, [&](int i, double x, double y, double, double c, double s) {
    frames.col(i) << x, y, c, s;
  });
}

// Calls use(frames) with the frames of posture q, on the stack when they fit.
template <typename Use>
void withFrames(const ArmModel& model, const Eigen::VectorXd& q, Use&& use) {
  checkPosture(model, q);
  if (model.dof() < kStackFrames) {
    StackFrames frames;
    fillFrames(model, q, frames);
    use(FramesRef(frames));
  } else {
    Eigen::Matrix4Xd frames;
    fillFrames(model, q, frames);
    use(FramesRef(frames));
  }
}

double currentLength(const ArmModel& model, const Eigen::VectorXd& q, int link) {
  const Joint& joint = model.joints[link];
  return joint.type == JointType::Prismatic ? joint.length + q[link] : joint.length;
}

CriticalPoint criticalPointFromFrames(const ArmModel& model, const Eigen::VectorXd& q,
                                      const FramesRef& frames, int link, const Obstacle& obstacle,
                                      CriticalPointRule rule) {
  // The link direction comes from the frame angle, not from (x_{i+1} - x_i) / l_i (Eq. 2.99),
  // so a link of zero length (a retracted prismatic joint) still has a direction.
  const Eigen::Vector2d start = frames.col(link).head<2>();
  const Eigen::Vector2d e = frames.col(link).tail<2>();
  const double length = currentLength(model, q, link);

  CriticalPoint cp;
  cp.link = link;
  cp.projection = e.dot(obstacle.centre - start);  // Eq. 2.100
  // A prismatic link with l_i + q_i < 0 reaches back from its joint along -e: the physical
  // segment is [min(0, L), max(0, L)] in the coordinate along e, whatever the sign of L.
  cp.alongLink = rule == CriticalPointRule::ClampToLink
                     ? std::clamp(cp.projection, std::min(length, 0.0), std::max(length, 0.0))
                     : cp.projection;
  cp.point = start + cp.alongLink * e;  // Eq. 2.101
  const Eigen::Vector2d offset = cp.point - obstacle.centre;
  cp.distance = offset.norm();  // Eq. 2.102
  cp.direction = cp.distance > 0.0 ? Eigen::Vector2d(offset / cp.distance)
                                   : Eigen::Vector2d(-e.y(), e.x());  // Eq. 2.103
  cp.active = cp.distance < obstacle.radius;
  return cp;
}

// Row `row` of J_c: -u^T J_xc (Eq. 2.109), with the critical point's Jacobian J_xc
// (Eq. 2.110) written out column by column instead of formed: a revolute joint j <= link moves
// the point by z x (x_c - x_j), a prismatic joint before the link along its own link, and the
// link's own prismatic joint only when the point is clamped to the far end, which then
// travels with the extension. Later joints do not move it.
void writeAvoidanceRow(const ArmModel& model, const FramesRef& frames, const CriticalPoint& cp,
                       bool atFarEnd, Eigen::MatrixXd& jacobian, int row) {
  const Eigen::Vector2d& u = cp.direction;
  for (int j = 0; j <= cp.link; ++j) {
    if (model.joints[j].type == JointType::Revolute) {
      const Eigen::Vector2d lever = cp.point - frames.col(j).head<2>();
      jacobian(row, j) = u.x() * lever.y() - u.y() * lever.x();  // -u . (-lever_y, lever_x)
    } else if (j < cp.link || atFarEnd) {
      jacobian(row, j) = -u.dot(frames.col(j).tail<2>());
    }
  }
}

}  // namespace

CriticalPoint criticalPoint(const ArmModel& model, const Eigen::VectorXd& q, int link,
                            const Obstacle& obstacle, CriticalPointRule rule) {
  if (link < 0 || link >= model.dof())
    throw std::invalid_argument("link index " + std::to_string(link) + " is outside 0.." +
                                std::to_string(model.dof() - 1));
  CriticalPoint cp;
  withFrames(model, q, [&](const FramesRef& frames) {
    cp = criticalPointFromFrames(model, q, frames, link, obstacle, rule);
  });
  return cp;
}

ObstacleAvoidanceTask::ObstacleAvoidanceTask(double weight, CriticalPointRule rule,
                                             double recoveryGain)
    : weight_(weight), rule_(rule), recoveryGain_(recoveryGain) {
  if (!std::isfinite(weight) || weight <= 0.0)
    throw std::invalid_argument("obstacle weight must be a number > 0");
  if (!std::isfinite(recoveryGain) || recoveryGain < 0.0)
    throw std::invalid_argument("obstacle recovery gain must be a number >= 0");
}

int ObstacleAvoidanceTask::rowCount(const ArmModel& model, const Environment& environment) const {
  return static_cast<int>(environment.obstacles().size()) * model.dof();
}

std::vector<CriticalPoint> ObstacleAvoidanceTask::criticalPoints(
    const ArmModel& model, const Eigen::VectorXd& q, const Environment& environment) const {
  checkObstacles(environment.obstacles());
  std::vector<CriticalPoint> result;
  withFrames(model, q, [&](const FramesRef& frames) {
    for (const Obstacle& obstacle : environment.obstacles())
      for (int link = 0; link < model.dof(); ++link)
        if (obstacle.guards(link))
          result.push_back(criticalPointFromFrames(model, q, frames, link, obstacle, rule_));
  });
  return result;
}

void ObstacleAvoidanceTask::evaluate(const ArmModel& model, const Eigen::VectorXd& q,
                                     const Environment& environment, TaskBlock& block) const {
  const std::vector<Obstacle>& obstacles = environment.obstacles();
  // Obstacles change between evaluations (dragged, moving), so they are checked here rather
  // than once at construction; a handful of comparisons per obstacle.
  checkObstacles(obstacles);
  const int n = model.dof();
  // Only the active pairs' rows are non-zero, and the block lists them: a warm block zeroes
  // the rows of the last evaluation instead of all obstacles x links of them.
  block.clearListedRows(rowCount(model, environment), n);
  block.name = name();
  // The broad phase answers for segments, so it serves the clamped rule only. Under the
  // infinite-line reading of Eq. 2.100-2.101 (docs/errata.md, E7) a link is active wherever
  // its line, unbounded both ways, passes within r_o of the centre: no box around the link
  // bounds that, and the one exact test, the line's distance to the centre, is Eq. 2.102
  // itself. So every pair is a candidate there and the critical point decides, as it does for
  // the candidates of the clamped rule; an inactive pair still writes nothing.
  ObstacleBroadPhase* broadPhase =
      rule_ == CriticalPointRule::ClampToLink ? environment.broadPhase() : nullptr;
  if (broadPhase)
    broadPhase->update(obstacles);
  withFrames(model, q, [&](const FramesRef& frames) {
    const auto visitPair = [&](int o, int link) {
      const Obstacle& obstacle = obstacles[static_cast<std::size_t>(o)];
      if (!obstacle.guards(link))
        return;
      const CriticalPoint cp = criticalPointFromFrames(model, q, frames, link, obstacle, rule_);
      if (!cp.active)
        return;
      const int row = o * n + link;
      // A point clamped to the link's far end moves with the link's extension too (at
      // L < 0 the far end lies behind the joint).
      const double length = currentLength(model, q, link);
      const bool atFarEnd = rule_ == CriticalPointRule::ClampToLink && length != 0.0 &&
                            (length > 0.0 ? cp.alongLink >= length : cp.alongLink <= length);
      writeAvoidanceRow(model, frames, cp, atFarEnd, block.jacobian, row);  // Eq. 2.109-2.110
      // z = -d, so a separating rate d-dot = k_r (r_o - d) enters with a minus sign.
      block.desiredRate[row] = -cp.direction.dot(obstacle.velocity)  // Eq. 2.106
                               - recoveryGain_ * (obstacle.radius - cp.distance);
      block.weights[row] = weight_;
      block.listedRows.push_back(row);
    };
    if (broadPhase) {
      // d_ci < r_o puts a point of the segment x_i x_{i+1} inside the SOI's disc, so the
      // segment's box meets the disc's box: no active pair is left out.
      for (int link = 0; link < n; ++link)
        for (int o : broadPhase->nearSegment(frames.col(link).head<2>(),
                                             frames.col(link + 1).head<2>(), 0.0))
          visitPair(o, link);
      std::sort(block.listedRows.begin(), block.listedRows.end());  // rows in ascending order
    } else {
      for (int o = 0; o < static_cast<int>(obstacles.size()); ++o)
        for (int link = 0; link < n; ++link)
          visitPair(o, link);
    }
  });
}

double obstacleClearance(const ArmModel& model, const Eigen::VectorXd& q,
                         const std::vector<Obstacle>& obstacles) {
  double clearance = std::numeric_limits<double>::infinity();
  for (const Obstacle& obstacle : obstacles)
    for (int link = 0; link < model.dof(); ++link)
      clearance =
          std::min(clearance, criticalPoint(model, q, link, obstacle).distance - obstacle.radius);
  return clearance;
}

}  // namespace redlab
