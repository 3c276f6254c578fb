#include "redlab/tasks/obstacle_task.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "redlab/kinematics.h"

namespace redlab {

bool Obstacle::guards(int link) const {
  return links.empty() || std::find(links.begin(), links.end(), link) != links.end();
}

CriticalPoint criticalPoint(const ArmModel& model, const Eigen::VectorXd& q, int link,
                            const Obstacle& obstacle, CriticalPointRule rule) {
  const Eigen::Matrix2Xd points = framePoints(model, q);
  const double angle = linkAngle(model, q, link);
  const double length = linkLength(model, q, link);
  // The link direction comes from the frame angle, not from (x_{i+1} - x_i) / l_i (Eq. 2.99),
  // so a link of zero length (a retracted prismatic joint) still has a direction.
  const Eigen::Vector2d e(std::cos(angle), std::sin(angle));
  const Eigen::Vector2d start = points.col(link);

  CriticalPoint cp;
  cp.link = link;
  cp.projection = e.dot(obstacle.centre - start);  // Eq. 2.100
  cp.alongLink = rule == CriticalPointRule::ClampToLink
                     ? std::clamp(cp.projection, 0.0, std::max(length, 0.0))
                     : cp.projection;
  cp.point = start + cp.alongLink * e;  // Eq. 2.101
  const Eigen::Vector2d offset = cp.point - obstacle.centre;
  cp.distance = offset.norm();  // Eq. 2.102
  cp.direction = cp.distance > 0.0 ? Eigen::Vector2d(offset / cp.distance)
                                   : Eigen::Vector2d(-e.y(), e.x());  // Eq. 2.103
  cp.active = cp.distance < obstacle.radius;
  return cp;
}

ObstacleAvoidanceTask::ObstacleAvoidanceTask(std::vector<Obstacle> obstacles, double weight,
                                             CriticalPointRule rule)
    : obstacles_(std::move(obstacles)), weight_(weight), rule_(rule) {
  if (!std::isfinite(weight) || weight <= 0.0)
    throw std::invalid_argument("obstacle weight must be a number > 0");
  for (std::size_t i = 0; i < obstacles_.size(); ++i) {
    const Obstacle& o = obstacles_[i];
    if (!o.centre.allFinite() || !o.velocity.allFinite() || !std::isfinite(o.radius) ||
        o.radius <= 0.0)
      throw std::invalid_argument("obstacle " + std::to_string(i + 1) +
                                  ": centre, velocity and radius must be finite, radius > 0");
  }
}

int ObstacleAvoidanceTask::rowCount(const ArmModel& model) const {
  return static_cast<int>(obstacles_.size()) * model.dof();
}

std::vector<CriticalPoint> ObstacleAvoidanceTask::criticalPoints(const ArmModel& model,
                                                                 const Eigen::VectorXd& q) const {
  std::vector<CriticalPoint> result;
  for (const Obstacle& obstacle : obstacles_)
    for (int link = 0; link < model.dof(); ++link)
      if (obstacle.guards(link))
        result.push_back(criticalPoint(model, q, link, obstacle, rule_));
  return result;
}

void ObstacleAvoidanceTask::evaluate(const ArmModel& model, const Eigen::VectorXd& q,
                                     TaskBlock& block) const {
  const int n = model.dof();
  const int rows = rowCount(model);
  if (block.rows() != rows || block.jacobian.cols() != n)
    block.resize(rows, n);
  block.name = name();
  block.jacobian.setZero();
  block.desiredRate.setZero();
  block.weights.setZero();
  Eigen::MatrixXd pointJacobian;
  for (std::size_t o = 0; o < obstacles_.size(); ++o) {
    const Obstacle& obstacle = obstacles_[o];
    for (int link = 0; link < n; ++link) {
      if (!obstacle.guards(link))
        continue;
      const CriticalPoint cp = criticalPoint(model, q, link, obstacle, rule_);
      if (!cp.active)
        continue;
      const int row = static_cast<int>(o) * n + link;
      // A point clamped to the link's far end moves with the link's extension too.
      const bool atFarEnd = rule_ == CriticalPointRule::ClampToLink && cp.alongLink > 0.0 &&
                            cp.alongLink >= linkLength(model, q, link);
      if (atFarEnd)
        pointJacobian = framePointJacobian(model, q, link + 1);
      else
        linkPointJacobian(model, q, link, cp.alongLink, pointJacobian);     // Eq. 2.110
      block.jacobian.row(row) = -cp.direction.transpose() * pointJacobian;  // Eq. 2.109
      block.desiredRate[row] = -cp.direction.dot(obstacle.velocity);        // Eq. 2.106
      block.weights[row] = weight_;
    }
  }
}

}  // namespace redlab
