#pragma once
/// \file
/// What surrounds the arm at one instant: the obstacles (Sec. 2.4.2), with where they are and
/// how fast they move. This is per-step data, kept apart from the problem (arm, method, task
/// parameters) as Pinocchio keeps GeometryData apart from GeometryModel: the tasks read it at
/// every evaluation, so a moving obstacle or an edited one rebuilds nothing.

#include <vector>

#include <Eigen/Core>

namespace redlab {

/// A circular Surface of Influence (SOI) around an obstacle, optionally moving.
struct Obstacle {
  Eigen::Vector2d centre{Eigen::Vector2d::Zero()};    ///< x_o (m)
  double radius{0.1};                                 ///< r_o (m), link thickness included
  Eigen::Vector2d velocity{Eigen::Vector2d::Zero()};  ///< x-dot_o (m/s), enters Eq. 2.106
  std::vector<int> links{};  ///< 0-based links it guards; empty means every link.

  bool guards(int link) const;
  bool operator==(const Obstacle& other) const;
  bool operator!=(const Obstacle& other) const { return !(*this == other); }
};

/// Throws std::invalid_argument naming the obstacle (1-based) unless every centre and velocity
/// is finite and every radius a finite number > 0.
void checkObstacles(const std::vector<Obstacle>& obstacles);

/// A view of the surroundings handed to AdditionalTask::evaluate(). It refers to obstacles the
/// caller owns (a scenario's, a session's) and copies nothing, so building one per step costs
/// no allocation; the obstacles must outlive the view. A default view has no obstacles.
class Environment {
 public:
  Environment() = default;
  /// Implicit, so that a scenario's obstacle list can be passed where an environment is asked.
  Environment(const std::vector<Obstacle>& obstacles) : obstacles_(&obstacles) {}  // NOLINT

  const std::vector<Obstacle>& obstacles() const { return obstacles_ ? *obstacles_ : none(); }

 private:
  static const std::vector<Obstacle>& none();
  const std::vector<Obstacle>* obstacles_{nullptr};
};

}  // namespace redlab
