// The obstacle-avoidance task (Sec. 2.4.2, Eq. 2.99-2.110) checked on its own: each active row
// is minus the gradient of the link's distance to the obstacle (finite differences on seeded
// random arms with revolute and prismatic joints), the desired rate cancels the obstacle's
// own approach (Eq. 2.106) and adds the push-out term k_r (r_o - d), and the rows follow the
// Environment handed to each evaluation rather than the task object.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/environment.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::centralDifference;
using samples::randomArm;
using samples::randomPosture;
using samples::uniform;

// An obstacle whose surface of influence reaches `link` at posture q: its centre a little to
// the side of a point strictly inside the link, so the critical point is interior and the
// distance is smooth in q.
Obstacle obstacleBeside(const ArmModel& arm, const Eigen::VectorXd& q, int link,
                        std::mt19937& rng) {
  const Eigen::Matrix2Xd points = framePoints(arm, q);
  const Eigen::Vector2d start = points.col(link);
  const Eigen::Vector2d end = points.col(link + 1);
  const Eigen::Vector2d along = end - start;
  const Eigen::Vector2d normal = Eigen::Vector2d(-along.y(), along.x()).normalized();
  Obstacle obstacle;
  const double side = uniform(rng, 0.05, 0.15) * (uniform(rng, 0.0, 1.0) < 0.5 ? -1.0 : 1.0);
  obstacle.centre = start + uniform(rng, 0.3, 0.7) * along + side * normal;
  obstacle.radius = std::abs(side) + 0.1;
  obstacle.velocity = Eigen::Vector2d(uniform(rng, -0.5, 0.5), uniform(rng, -0.5, 0.5));
  obstacle.links = {link};
  return obstacle;
}

// A link long enough that a point strictly inside it exists (prismatic links can retract).
bool linkIsLong(const ArmModel& arm, const Eigen::VectorXd& q, int link) {
  const Eigen::Matrix2Xd points = framePoints(arm, q);
  return (points.col(link + 1) - points.col(link)).norm() > 0.2;
}

TEST(ObstacleTask, ActiveRowIsMinusTheGradientOfTheDistance) {
  int checked = 0;
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const ArmModel arm = randomArm(seed, 3 + static_cast<int>(seed % 6));
    std::mt19937 rng(seed * 7919u);
    const Eigen::VectorXd q = randomPosture(arm, rng);
    const int link = static_cast<int>(seed % arm.dof());
    if (!linkIsLong(arm, q, link))
      continue;
    const std::vector<Obstacle> obstacles{obstacleBeside(arm, q, link, rng)};
    const ObstacleAvoidanceTask task(1000.0);
    TaskBlock block;
    task.evaluate(arm, q, obstacles, block);
    const int row = link;  // one obstacle: row = link
    ASSERT_GT(block.weights[row], 0.0) << "seed " << seed;
    // Eq. 2.109-2.110 against d(q) = |x_c(q) - x_o| (Eq. 2.102) differentiated numerically.
    const Eigen::MatrixXd gradient = centralDifference(
        [&](const Eigen::VectorXd& at) {
          return Eigen::VectorXd::Constant(1, criticalPoint(arm, at, link, obstacles[0]).distance);
        },
        q, 1e-7);
    EXPECT_LT((block.jacobian.row(row) + gradient.row(0)).cwiseAbs().maxCoeff(), 1e-6)
        << "seed " << seed << "\nJ_c " << block.jacobian.row(row) << "\n-grad d "
        << -gradient.row(0);
    // Joints after the link do not move its critical point.
    for (int j = link + 1; j < arm.dof(); ++j)
      EXPECT_EQ(block.jacobian(row, j), 0.0);
    ++checked;
  }
  EXPECT_GE(checked, 25) << "enough random arms had a link long enough to test";
}

TEST(ObstacleTask, PointClampedToTheFarEndOfAPrismaticLinkMovesWithItsExtension) {
  // A PRR arm whose first (prismatic) link points along x; the obstacle lies beyond its end,
  // so the clamped critical point is the link's tip and moves with q1.
  const ArmModel arm = prrArm();
  const Eigen::VectorXd q = Eigen::Vector3d(0.2, 0.9, 0.3);
  const Eigen::Matrix2Xd points = framePoints(arm, q);
  Obstacle obstacle;
  obstacle.centre = points.col(1) + Eigen::Vector2d(0.05, -0.08);
  obstacle.radius = 0.2;
  obstacle.links = {0};
  const std::vector<Obstacle> obstacles{obstacle};
  TaskBlock block;
  ObstacleAvoidanceTask(1000.0).evaluate(arm, q, obstacles, block);
  ASSERT_GT(block.weights[0], 0.0);
  const Eigen::MatrixXd gradient = centralDifference(
      [&](const Eigen::VectorXd& at) {
        return Eigen::VectorXd::Constant(1, criticalPoint(arm, at, 0, obstacle).distance);
      },
      q, 1e-7);
  EXPECT_LT((block.jacobian.row(0) + gradient.row(0)).cwiseAbs().maxCoeff(), 1e-6);
  EXPECT_NE(block.jacobian(0, 0), 0.0);
}

// A prismatic link whose length l_i + q_i is negative reaches back from its
// joint; the clamp rule used [0, L] as if L >= 0, so it pinned the critical point to the joint
// and never saw an obstacle beside the physical segment (an outside check found 0 active steps
// where the segment was inside r_o for 211).
TEST(ObstacleTask, APrismaticLinkOfNegativeLengthIsClampedToItsPhysicalSegment) {
  const ArmModel arm = prrArm();  // l1 = 0: link 1 is the segment from the base to (q1, 0)
  const Eigen::VectorXd q = Eigen::Vector3d(-0.3, 0.9, 0.3);
  Obstacle beside;
  beside.centre = Eigen::Vector2d(-0.15, 0.05);  // 5 cm above the middle of the segment
  beside.radius = 0.1;
  beside.links = {0};
  const CriticalPoint cp = criticalPoint(arm, q, 0, beside);
  EXPECT_NEAR(cp.alongLink, -0.15, 1e-12);
  EXPECT_NEAR(cp.distance, 0.05, 1e-12);
  EXPECT_TRUE(cp.active);

  // Beyond the far end, behind the base: clamped to L = -0.3, and that point moves with q1, so
  // the row is minus the gradient of the distance including the q1 column.
  Obstacle behind = beside;
  behind.centre = Eigen::Vector2d(-0.36, -0.04);
  const CriticalPoint end = criticalPoint(arm, q, 0, behind);
  EXPECT_NEAR(end.alongLink, -0.3, 1e-12);
  ASSERT_TRUE(end.active);
  TaskBlock block;
  const std::vector<Obstacle> obstacles{behind};
  ObstacleAvoidanceTask(1000.0).evaluate(arm, q, obstacles, block);
  ASSERT_GT(block.weights[0], 0.0);
  const Eigen::MatrixXd gradient = centralDifference(
      [&](const Eigen::VectorXd& at) {
        return Eigen::VectorXd::Constant(1, criticalPoint(arm, at, 0, behind).distance);
      },
      q, 1e-7);
  EXPECT_LT((block.jacobian.row(0) + gradient.row(0)).cwiseAbs().maxCoeff(), 1e-6)
      << block.jacobian.row(0) << " vs " << -gradient.row(0);
  EXPECT_NE(block.jacobian(0, 0), 0.0);
}

TEST(ObstacleTask, DesiredRateCancelsTheObstaclesApproachAndPushesOut) {
  std::mt19937 rng(4242);
  const ArmModel arm = randomArm(11, 5);
  Eigen::VectorXd q = randomPosture(arm, rng);
  int link = 0;
  while (!linkIsLong(arm, q, link)) {
    q = randomPosture(arm, rng);
    link = (link + 1) % arm.dof();
  }
  std::vector<Obstacle> obstacles{obstacleBeside(arm, q, link, rng)};
  const Obstacle& obstacle = obstacles[0];
  // With the arm still, d changes at d-dot = -u^T x-dot_o as the obstacle moves (Eq. 2.106):
  // measured by moving the obstacle, not read from the task.
  auto distanceWithCentre = [&](const Eigen::Vector2d& centre) {
    Obstacle moved = obstacle;
    moved.centre = centre;
    return criticalPoint(arm, q, link, moved).distance;
  };
  const double h = 1e-6;
  const double approach = (distanceWithCentre(obstacle.centre + h * obstacle.velocity) -
                           distanceWithCentre(obstacle.centre - h * obstacle.velocity)) /
                          (2.0 * h);
  TaskBlock book;
  ObstacleAvoidanceTask(1000.0).evaluate(arm, q, obstacles, book);
  // z = -d and z-dot = J_c q-dot + u^T x-dot_o = 0 asks J_c q-dot = -u^T x-dot_o = d-dot.
  EXPECT_NEAR(book.desiredRate[link], approach, 1e-8);
  // The push-out gain asks the link to separate at k_r (r_o - d) on top of that.
  const double gain = 2.0;
  TaskBlock pushing;
  ObstacleAvoidanceTask(1000.0, CriticalPointRule::ClampToLink, gain)
      .evaluate(arm, q, obstacles, pushing);
  const double d = criticalPoint(arm, q, link, obstacle).distance;
  ASSERT_LT(d, obstacle.radius);
  EXPECT_NEAR(pushing.desiredRate[link], approach - gain * (obstacle.radius - d), 1e-8);
  EXPECT_EQ(pushing.jacobian, book.jacobian) << "the gain changes only the desired rate";
}

TEST(ObstacleTask, RowsAreObstacleMajorAndOnlyGuardedActivePairsHaveWeight) {
  const ArmModel arm = prrArm();
  const Eigen::VectorXd q = Eigen::Vector3d(0.0, 0.5, 0.5);
  Obstacle nearLinkTwo;  // Example 2.9's obstacle, guarding link 2 only
  nearLinkTwo.centre = Eigen::Vector2d(0.6, 0.0);
  nearLinkTwo.radius = 0.35;
  nearLinkTwo.links = {1};
  Obstacle far;
  far.centre = Eigen::Vector2d(-3.0, -3.0);
  far.radius = 0.1;
  const std::vector<Obstacle> obstacles{nearLinkTwo, far};
  const ObstacleAvoidanceTask task(1000.0);
  EXPECT_EQ(task.rowCount(arm, obstacles), 2 * 3);
  TaskBlock block;
  task.evaluate(arm, q, obstacles, block);
  ASSERT_EQ(block.rows(), 6);
  EXPECT_EQ(block.name, "obstacles");
  const Eigen::VectorXd expected = (Eigen::VectorXd(6) << 0, 1000, 0, 0, 0, 0).finished();
  EXPECT_EQ(block.weights, expected);
  EXPECT_EQ(block.jacobian.row(0), Eigen::RowVector3d::Zero()) << "link 1 is not guarded";
  EXPECT_TRUE(block.jacobian.bottomRows(3).isZero()) << "the far obstacle touches nothing";
  // The critical points of the guarded pairs, in row order: (O1, link 2), then O2's three.
  const std::vector<CriticalPoint> points = task.criticalPoints(arm, q, obstacles);
  ASSERT_EQ(points.size(), 4u);
  EXPECT_EQ(points[0].link, 1);
  EXPECT_TRUE(points[0].active);
  EXPECT_FALSE(points[1].active);
}

TEST(ObstacleTask, FollowsTheEnvironmentOfEachEvaluation) {
  // One task object; the obstacle moves between evaluations, as in the app's live loop.
  const ArmModel arm = prrArm();
  const Eigen::VectorXd q = Eigen::Vector3d(0.0, 0.5, 0.5);
  const ObstacleAvoidanceTask task(1000.0);
  std::vector<Obstacle> obstacles(1);
  obstacles[0].radius = 0.35;
  obstacles[0].centre = Eigen::Vector2d(-2.0, 0.0);
  TaskBlock block;
  task.evaluate(arm, q, obstacles, block);
  EXPECT_EQ(block.activeRows(), 0);
  const double* storage = block.jacobian.data();
  obstacles[0].centre = Eigen::Vector2d(0.6, 0.0);
  task.evaluate(arm, q, obstacles, block);
  EXPECT_GT(block.activeRows(), 0);
  EXPECT_EQ(block.jacobian.data(), storage) << "same size, same storage";
  // No environment, no rows.
  TaskBlock empty;
  task.evaluate(arm, q, Environment{}, empty);
  EXPECT_EQ(empty.rows(), 0);
  EXPECT_EQ(task.rowCount(arm, Environment{}), 0);
}

TEST(ObstacleTask, RefusesBadParametersAndObstacles) {
  EXPECT_THROW(ObstacleAvoidanceTask(0.0), std::invalid_argument);
  EXPECT_THROW(ObstacleAvoidanceTask(-1.0), std::invalid_argument);
  EXPECT_THROW(ObstacleAvoidanceTask(1000.0, CriticalPointRule::ClampToLink, -0.1),
               std::invalid_argument);
  const ArmModel arm = prrArm();
  const Eigen::VectorXd q = Eigen::Vector3d(0.0, 0.5, 0.5);
  std::vector<Obstacle> obstacles(1);
  obstacles[0].centre = Eigen::Vector2d(std::numeric_limits<double>::quiet_NaN(), 0.0);
  TaskBlock block;
  EXPECT_THROW(ObstacleAvoidanceTask(1000.0).evaluate(arm, q, obstacles, block),
               std::invalid_argument);
  obstacles[0].centre = Eigen::Vector2d::Zero();
  obstacles[0].radius = 0.0;
  EXPECT_THROW(checkObstacles(obstacles), std::invalid_argument);
}

TEST(ObstacleClearance, IsTheSmallestGapToASurfaceOfInfluence) {
  const ArmModel arm = prrArm();
  Obstacle obstacle;
  obstacle.centre = Eigen::Vector2d(0.0, -1.0);
  obstacle.radius = 0.2;
  // All links lie on or above the x axis here: the base link is 1 m from the centre.
  EXPECT_NEAR(obstacleClearance(arm, Eigen::Vector3d(0.0, 0.5, 0.5), {obstacle}), 0.8, 1e-12);
  EXPECT_TRUE(std::isinf(obstacleClearance(arm, Eigen::Vector3d(0.0, 0.5, 0.5), {})));
}

}  // namespace
}  // namespace redlab
