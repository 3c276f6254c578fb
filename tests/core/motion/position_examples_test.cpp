// Examples 2.6-2.9: the position-level algorithm of Sec. 2.3 with the book's step-4 methods
// reproduces the printed final postures (Eq. 2.73, 2.84, 2.98, 2.122) to 4 decimals.

#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/costs.h"
#include "redlab/methods/tasks/joint_limit_task.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/trajectory.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::kPrinted;

void expectPrinted(const Eigen::VectorXd& actual, std::initializer_list<double> printed) {
  ASSERT_EQ(actual.size(), static_cast<Eigen::Index>(printed.size()));
  int i = 0;
  for (double value : printed) {
    EXPECT_NEAR(actual[i], value, kPrinted) << "entry " << i + 1;
    ++i;
  }
}

TrajectoryPlan bookPlan(Eigen::Vector3d q1, Eigen::Vector2d target, double alpha) {
  TrajectoryPlan plan;
  plan.initialPosture = q1;
  plan.target = target;
  plan.period = 10.0;
  plan.intervals = 1000;
  plan.deceleration = alpha;
  return plan;
}

TEST(Example2_6, DampedLeastSquaresTrajectory) {
  RedundancyProblem problem;
  problem.model = prrArm();
  problem.settings.method = Method::DampedLeastSquares;
  problem.settings.lambda = 0.1;
  const TrajectoryResult result = runTrajectory(
      problem, bookPlan(Eigen::Vector3d::Zero(), Eigen::Vector2d(1.25, 0.25), 2.0), {});
  ASSERT_FALSE(result.failed) << result.message;
  ASSERT_EQ(result.size(), 1001);
  expectPrinted(result.sample(0).x, {1.0, 0.0});  // x_1
  expectPrinted(result.last().q, {0.2830, 0.2040, 0.0979});
  expectPrinted(result.last().x, {1.2500, 0.2500});
  EXPECT_TRUE(result.reachedTarget);
  EXPECT_DOUBLE_EQ(result.last().time, 10.0);
  // "The path of the end-effector is very close to the planned linear path."
  EXPECT_LT(result.history.pathDeviation().maxCoeff(), 5e-3);
}

TEST(Example2_7, JointLimitsByInequalityConstraints) {
  RedundancyProblem problem;
  problem.model = prrArm();
  problem.model.joints[1].limits =
      JointLimits{-std::numeric_limits<double>::infinity(), 0.1, 0.02};  // q2max, tau2
  problem.settings.method = Method::ConfigurationControl;
  problem.settings.mainWeights = Eigen::Vector2d(3, 3);  // Eq. 2.83
  problem.settings.dampingWeights = Eigen::Vector3d::Constant(0.1);
  problem.tasks.push_back(std::make_shared<JointLimitTask>(50.0));  // Eq. 2.81
  const TrajectoryResult result = runTrajectory(
      problem, bookPlan(Eigen::Vector3d::Zero(), Eigen::Vector2d(1.25, 0.25), 2.0), {});
  ASSERT_FALSE(result.failed) << result.message;
  expectPrinted(result.last().q, {0.2962, 0.0887, 0.3353});  // Eq. 2.84
  expectPrinted(result.last().x, {1.2500, 0.2500});
  // "The second joint stops close to its limit at q2 ~ 0.0887": it never passes the limit.
  double highest = -1.0;
  bool wasActive = false;
  for (int k = 0; k < result.size(); ++k) {
    highest = std::max(highest, result.history.q()(1, k));
    wasActive = wasActive || result.history.activeTaskBits(k) != 0;
  }
  EXPECT_LT(highest, 0.1);
  EXPECT_GT(highest, 0.08);  // it did enter the buffer
  EXPECT_TRUE(wasActive);
}

TEST(Example2_8, JointLimitsByKinematicOptimization) {
  // The printed posture follows with Delta q2 = 0.1, half the range [-0.1, 0.1] the text
  // states (erratum E6): the gradient is then K22 / Delta q2 = 0.1 instead of 0.05.
  RedundancyProblem problem;
  problem.model = prrArm();
  problem.settings.method = Method::NullSpace;
  problem.settings.nullSpaceLambda = 0.1;  // damped inverse in both terms, Eq. 2.94-2.97
  JointRangeWeights weights;
  weights.centre = Eigen::Vector3d::Zero();
  weights.range = Eigen::Vector3d(1.0, 0.1, 1.0);
  weights.gain = Eigen::Vector3d(0.0, 0.01, 0.0);
  problem.cost = std::make_shared<PNormJointRangeCost>(weights, 2.0);
  const TrajectoryResult result = runTrajectory(
      problem, bookPlan(Eigen::Vector3d::Zero(), Eigen::Vector2d(1.25, 0.25), 3.0), {});
  ASSERT_FALSE(result.failed) << result.message;
  expectPrinted(result.last().q, {0.3116, 0.0193, 0.4821});  // Eq. 2.98
  expectPrinted(result.last().x, {1.2500, 0.2500});
  // "The second joint operates well within its limits."
  EXPECT_LE(result.history.q().row(1).maxCoeff(), 0.1);
  EXPECT_GE(result.history.q().row(1).minCoeff(), -0.1);
}

TEST(Example2_8, TheLiteralRangeBreaksTheLimit) {
  // With Delta q2 = 0.2 as printed, joint 2 ends at 0.1095, outside [-0.1, 0.1]: the reason
  // the text's own claim rules this reading out.
  RedundancyProblem problem;
  problem.model = prrArm();
  problem.settings.method = Method::NullSpace;
  problem.settings.nullSpaceLambda = 0.1;
  JointRangeWeights weights;
  weights.centre = Eigen::Vector3d::Zero();
  weights.range = Eigen::Vector3d(1.0, 0.2, 1.0);
  weights.gain = Eigen::Vector3d(0.0, 0.01, 0.0);
  problem.cost = std::make_shared<PNormJointRangeCost>(weights, 2.0);
  const TrajectoryResult result = runTrajectory(
      problem, bookPlan(Eigen::Vector3d::Zero(), Eigen::Vector2d(1.25, 0.25), 3.0), {});
  EXPECT_NEAR(result.last().q[1], 0.1095, kPrinted);
}

RedundancyProblem example2_9(CriticalPointRule rule) {
  RedundancyProblem problem;
  problem.model = prrArm();
  problem.settings.method = Method::ConfigurationControl;
  problem.settings.mainWeights = Eigen::Vector2d::Ones();  // Eq. 2.121
  problem.settings.dampingWeights = Eigen::Vector3d::Constant(0.1);
  problem.tasks.push_back(std::make_shared<ObstacleAvoidanceTask>(1000.0, rule));
  return problem;
}

// The one obstacle of Example 2.9, guarding only link 2.
std::vector<Obstacle> example2_9Obstacles() {
  Obstacle obstacle;
  obstacle.centre = Eigen::Vector2d(0.6, 0.0);
  obstacle.radius = 0.15;
  obstacle.links = {1};  // only link 2
  return {obstacle};
}

TEST(Example2_9, ObstacleAvoidanceByConfigurationControl) {
  // The book treats link 2 as an infinite line (alpha_2 unclamped, Eq. 2.100): with it the
  // printed posture follows. alpha_2 exceeds l2 = 0.5 for part of the run (erratum E7).
  const TrajectoryResult result =
      runTrajectory(example2_9(CriticalPointRule::InfiniteLine),
                    bookPlan(Eigen::Vector3d(0, 0.5, 0.5), Eigen::Vector2d(1.15, 0.15), 3.0),
                    example2_9Obstacles());
  ASSERT_FALSE(result.failed) << result.message;
  expectPrinted(result.last().q, {0.1841, 0.3668, -0.4254});  // Eq. 2.122
  expectPrinted(result.last().x, {1.1500, 0.1500});
}

TEST(Example2_9, ClampedCriticalPointKeepsLinkTwoOutsideTheObstacle) {
  const ArmModel arm = prrArm();
  const RedundancyProblem problem = example2_9(CriticalPointRule::ClampToLink);
  const TrajectoryResult result = runTrajectory(
      problem, bookPlan(Eigen::Vector3d(0, 0.5, 0.5), Eigen::Vector2d(1.15, 0.15), 3.0),
      example2_9Obstacles());
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget);
  // The clamped rule ends near, but not at, the printed posture.
  EXPECT_NEAR(result.last().q[0], 0.1843, 1e-3);
  EXPECT_NEAR(result.last().q[2], -0.4273, 1e-3);
  // The guarded link never touches the obstacle itself (r = 0.15 is its surface of influence).
  Obstacle obstacle;
  obstacle.centre = Eigen::Vector2d(0.6, 0.0);
  obstacle.radius = 0.15;
  double closest = 1e9;
  for (int k = 0; k < result.size(); ++k)
    closest =
        std::min(closest, criticalPoint(arm, result.history.q().col(k), 1, obstacle).distance);
  EXPECT_GT(closest, 0.1);
}

}  // namespace
}  // namespace redlab
