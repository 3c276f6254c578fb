// Moving obstacles in the session: Box2D glides them inside the walls, every arm's avoidance
// task reads them where they are (Eq. 2.106), and nothing is rebuilt while they move.
#include <gtest/gtest.h>

#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;

TEST(SessionMovingObstacles, GlideInsideTheWallsWithoutRebuildingTheTasks) {
  LabSession session;
  const Eigen::Vector2d start = session.obstacles()[0].centre;
  const AdditionalTask* avoidance = session.scenario().problem.tasks.back().get();
  ASSERT_TRUE(session.apply(edit::SetObstacleVelocity{0, Eigen::Vector2d(0.0, 0.4)}).ok());
  ASSERT_TRUE(session.anyObstacleMoving());
  runFrames(session, 30);
  EXPECT_NEAR(session.obstacles()[0].centre.y() - start.y(), 0.4 * 0.5, 1e-3)
      << "half a second at 0.4 m/s";
  EXPECT_EQ(session.scenario().problem.tasks.back().get(), avoidance);
  runFrames(session, 600);
  const ObstacleMotion& walls = session.obstacleMotion();
  const Obstacle& obstacle = session.obstacles()[0];
  EXPECT_LE(obstacle.centre.y() + obstacle.radius, walls.upper().y() + 1e-3);
  EXPECT_GE(obstacle.centre.y() - obstacle.radius, walls.lower().y() - 1e-3);
  EXPECT_TRUE(session.posture().allFinite());
}

TEST(SessionMovingObstacles, TheAvoidanceTaskSeesTheObstaclesVelocity) {
  LabSession session;
  // An obstacle sliding down onto link 3 from above: the task's desired rate of an active row
  // is -u^T x-dot_o - k_r (r_o - d) (Eq. 2.106 with the push-out term).
  runFrames(session, 5);
  const Eigen::Matrix2Xd points = framePoints(session.model(), session.posture());
  const Eigen::Vector2d onLink = 0.5 * (points.col(2) + points.col(3));
  const Eigen::Vector2d velocity(0.0, -0.3);
  ASSERT_TRUE(session.apply(edit::MoveObstacle{0, onLink + Eigen::Vector2d(0.0, 0.05)}).ok());
  ASSERT_TRUE(session.apply(edit::SetObstacleVelocity{0, velocity}).ok());
  session.step();
  const RateStep& rates = session.lastStep().rates;
  ASSERT_EQ(rates.blocks.size(), 2u);
  const TaskBlock& block = rates.blocks[1];
  ASSERT_EQ(block.name, "obstacles");
  ASSERT_GT(block.activeRows(), 0);
  bool seen = false;
  for (int row = 0; row < block.rows(); ++row) {
    if (block.weights[row] <= 0.0)
      continue;
    const CriticalPoint cp =
        criticalPoint(session.model(), session.trace()[session.trace().size() - 2].q, row,
                      session.obstacles()[0]);
    const double expected = -cp.direction.dot(session.obstacles()[0].velocity) -
                            session.recoveryGain(SessionTask::Obstacles) *
                                (session.obstacles()[0].radius - cp.distance);
    EXPECT_NEAR(block.desiredRate[row], expected, 1e-9);
    seen = true;
  }
  EXPECT_TRUE(seen);
}

TEST(SessionMovingObstacles, StoppingAnObstacleKeepsItWhereItIs) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetObstacleVelocity{0, Eigen::Vector2d(0.2, 0.0)}).ok());
  runFrames(session, 10);
  ASSERT_TRUE(session.apply(edit::SetObstacleVelocity{0, Eigen::Vector2d::Zero()}).ok());
  const Eigen::Vector2d stopped = session.obstacles()[0].centre;
  runFrames(session, 10);
  EXPECT_EQ(session.obstacles()[0].centre, stopped);
  EXPECT_FALSE(session.anyObstacleMoving());
}

}  // namespace
}  // namespace redlab
