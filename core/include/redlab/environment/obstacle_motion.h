#pragma once
/// \file
/// Moving obstacles for the live loop: Box2D integrates each obstacle's motion at its velocity
/// x-dot_o inside a walled rectangle, bouncing elastically off the walls and off each other.
/// The avoidance task then sees the obstacle's velocity (Eq. 2.106). Box2D stays in the .cpp.

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/environment.h"

namespace redlab {

class ObstacleMotion {
 public:
  /// Walls along the rectangle [lower, upper] (m). Throws std::invalid_argument unless it is
  /// finite and non-empty.
  ObstacleMotion(const Eigen::Vector2d& lower, const Eigen::Vector2d& upper);
  ~ObstacleMotion();
  ObstacleMotion(ObstacleMotion&&) noexcept;
  ObstacleMotion& operator=(ObstacleMotion&&) noexcept;

  /// Advances every obstacle with a non-zero velocity by dt (s), writing back centre and
  /// velocity. Obstacles at rest stay put (they are walls to the moving ones). Positions and
  /// velocities are read from `obstacles` first, so edits between steps take effect; an
  /// obstacle whose disc lies outside the walls is left where it is.
  void step(std::vector<Obstacle>& obstacles, double dt);

  const Eigen::Vector2d& lower() const { return lower_; }
  const Eigen::Vector2d& upper() const { return upper_; }

 private:
  struct World;
  Eigen::Vector2d lower_;
  Eigen::Vector2d upper_;
  std::unique_ptr<World> world_;
};

}  // namespace redlab
