// Moving obstacles: Box2D glides them at their velocity and bounces them off the walls.
#include <gtest/gtest.h>

#include <stdexcept>

#include "redlab/environment/obstacle_motion.h"

namespace redlab {
namespace {

Obstacle disc(const Eigen::Vector2d& centre, const Eigen::Vector2d& velocity, double radius) {
  Obstacle obstacle;
  obstacle.centre = centre;
  obstacle.velocity = velocity;
  obstacle.radius = radius;
  return obstacle;
}

TEST(ObstacleMotion, GlidesAtItsVelocity) {
  ObstacleMotion motion(Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2));
  std::vector<Obstacle> obstacles = {disc({0, 0}, {0.3, 0.1}, 0.1)};
  for (int k = 0; k < 60; ++k)
    motion.step(obstacles, 1.0 / 60.0);
  // Float arithmetic inside Box2D: agreement to about 1e-5 m.
  EXPECT_NEAR(obstacles[0].centre.x(), 0.3, 1e-4);
  EXPECT_NEAR(obstacles[0].centre.y(), 0.1, 1e-4);
  EXPECT_NEAR(obstacles[0].velocity.x(), 0.3, 1e-5);
}

TEST(ObstacleMotion, BouncesOffAWallAndStaysInside) {
  ObstacleMotion motion(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  std::vector<Obstacle> obstacles = {disc({0.5, 0}, {0.5, 0}, 0.1)};
  double rightmost = 0.0;
  for (int k = 0; k < 180; ++k) {  // 3 s: it meets the wall at x = 1 after 0.8 s
    motion.step(obstacles, 1.0 / 60.0);
    rightmost = std::max(rightmost, obstacles[0].centre.x());
  }
  EXPECT_LT(rightmost, 1.0 - 0.1 + 0.01) << "the disc stays inside the walls";
  EXPECT_LT(obstacles[0].velocity.x(), -0.45) << "elastic: it comes back at its speed";
  EXPECT_NEAR(obstacles[0].centre.y(), 0.0, 1e-6);
}

TEST(ObstacleMotion, ObstaclesAtRestStayPutAndBlockMovingOnes) {
  ObstacleMotion motion(Eigen::Vector2d(-2, -2), Eigen::Vector2d(2, 2));
  std::vector<Obstacle> obstacles = {disc({0, 0}, {0.6, 0}, 0.1), disc({0.5, 0}, {0, 0}, 0.1)};
  for (int k = 0; k < 120; ++k)
    motion.step(obstacles, 1.0 / 60.0);
  EXPECT_EQ(obstacles[1].centre, Eigen::Vector2d(0.5, 0.0));
  EXPECT_LT(obstacles[0].centre.x(), 0.3 + 1e-3) << "it bounced off the resting one";
  EXPECT_LT(obstacles[0].velocity.x(), 0.0);
}

TEST(ObstacleMotion, RefusesEmptyWallsAndBadSteps) {
  EXPECT_THROW(ObstacleMotion(Eigen::Vector2d(1, 0), Eigen::Vector2d(0, 1)), std::invalid_argument);
  ObstacleMotion motion(Eigen::Vector2d(-1, -1), Eigen::Vector2d(1, 1));
  std::vector<Obstacle> obstacles;
  EXPECT_THROW(motion.step(obstacles, 0.0), std::invalid_argument);
}

}  // namespace
}  // namespace redlab
