// The live loop of the desktop app: it reaches reachable targets with every method, stays calm
// in front of unreachable ones, and keeps the posture when a step cannot be taken.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/live_step.h"

namespace redlab {
namespace {

RedundancyProblem prrProblem(Method method) {
  RedundancyProblem problem;
  problem.model = prrArm();
  problem.settings.method = method;
  problem.settings.lambda = 0.1;
  return problem;
}

// Runs `steps` live steps and returns the largest joint move of the last step.
double runLive(const RedundancyProblem& problem, const Eigen::VectorXd& target, int steps,
               Eigen::VectorXd& q, LiveStepResult& result) {
  VelocityResolver resolver(problem.settings);
  const LiveStepOptions options;
  Eigen::VectorXd before = q;
  for (int k = 0; k < steps; ++k) {
    before = q;
    liveStep(problem, {}, resolver, options, target, q, result);
  }
  return (q - before).cwiseAbs().maxCoeff();
}

class LiveStepEveryMethod : public ::testing::TestWithParam<Method> {};

TEST_P(LiveStepEveryMethod, ReachesAReachableTarget) {
  const RedundancyProblem problem = prrProblem(GetParam());
  Eigen::VectorXd q(3);
  q << 0.0, 0.5, 0.5;
  const Eigen::Vector2d target(1.15, 0.15);
  LiveStepResult result;
  runLive(problem, target, 600, q, result);  // ten seconds at 60 Hz
  ASSERT_TRUE(result.ok()) << result.message;
  const Eigen::VectorXd x = forwardKinematics(problem.model, q, problem.space);
  // Damped least squares has no steady-state error under feedback: only lambda slows it down.
  EXPECT_LT((x - target).norm(), 1e-4);
  EXPECT_TRUE(q.allFinite());
}

TEST_P(LiveStepEveryMethod, StaysCalmBeforeAnUnreachableTarget) {
  const RedundancyProblem problem = prrProblem(GetParam());
  Eigen::VectorXd q(3);
  q << 0.0, 0.5, 0.5;
  // l2 + l3 = 1 m, so y = 1.6 m is out of reach whatever the prismatic joint does.
  const Eigen::Vector2d target(0.4, 1.6);
  LiveStepResult result;
  const double lastMove = runLive(problem, target, 900, q, result);
  ASSERT_TRUE(q.allFinite());
  const Eigen::VectorXd x = forwardKinematics(problem.model, q, problem.space);
  EXPECT_GT(x[1], 0.99) << "stretched toward the target";
  // The damped methods slide the base under the target. The undamped ones may stop short:
  // near the boundary their rates point almost along the singular direction, and the live
  // loop holds the posture rather than let such a step overshoot (the lesson of Sec. 2.2.3).
  // Damped means a lambda of Eq. 2.47 or a W_v of Eq. 2.59.
  const MethodInfo& info = methodInfo(GetParam());
  const bool damped =
      info.reads(ParameterField::Lambda) || info.reads(ParameterField::DampingWeights);
  if (damped) {
    EXPECT_NEAR(x[0], 0.4, 1e-2) << "below the target";
  }
  // Calm: after 15 s the arm moves less than 0.1 mrad (or 0.1 mm) per frame.
  EXPECT_LT(lastMove, 1e-4);
}

TEST_P(LiveStepEveryMethod, AHeldJointStaysWhileTheOthersReachTheTarget) {
  // A pose drag holds its joint; the live step moves the others only,
  // solving without the held joint's column, so they still bring the tip to the target.
  const RedundancyProblem problem = prrProblem(GetParam());
  VelocityResolver resolver(problem.settings);
  Eigen::VectorXd q(3);
  q << 0.0, 0.5, 0.5;
  // Reachable with q2 = 0.5 rad: q1 = 0.219 m, q3 = -0.681 rad.
  const Eigen::Vector2d target(1.15, 0.15);
  LiveStepResult result;
  for (int k = 0; k < 600; ++k) {
    liveStep(problem, {}, resolver, {}, target, q, result, /*heldJoint=*/1);
    ASSERT_TRUE(result.ok()) << result.message;
    ASSERT_EQ(result.jointRates[1], 0.0);
  }
  EXPECT_EQ(q[1], 0.5) << "only the drag moves a held joint";
  EXPECT_LT((forwardKinematics(problem.model, q, problem.space) - target).norm(), 1e-4);
  // The step's J_e is the arm's with the joint locked.
  EXPECT_EQ(result.rates.jacobian.col(1).norm(), 0.0);
}

INSTANTIATE_TEST_SUITE_P(Methods, LiveStepEveryMethod,
                         ::testing::Values(Method::PseudoInverse, Method::NullSpace,
                                           Method::DampedLeastSquares,
                                           Method::ConfigurationControl),
                         [](const ::testing::TestParamInfo<Method>& info) {
                           return std::string(methodInfo(info.param).key);
                         });

TEST(LiveStep, LimitsTheCommandedSpeedAndJointRates) {
  const RedundancyProblem problem = prrProblem(Method::PseudoInverse);
  VelocityResolver resolver(problem.settings);
  LiveStepOptions options;
  options.maxSpeed = 0.2;
  options.maxJointRate = 0.05;
  Eigen::VectorXd q(3);
  q << 0.0, 0.5, 0.5;
  LiveStepResult result;
  liveStep(problem, {}, resolver, options, Eigen::Vector2d(2.0, 0.0), q, result);
  ASSERT_TRUE(result.ok());
  EXPECT_NEAR(result.plannedVelocity.norm(), 0.2, 1e-12);
  EXPECT_NEAR(result.jointRates.cwiseAbs().maxCoeff(), 0.05, 1e-12);
  EXPECT_LT(result.rateScale, 1.0);
  // The scaled rates point the same way as the method's answer.
  EXPECT_NEAR(result.jointRates.normalized().dot(result.rates.resolution.jointRates.normalized()),
              1.0, 1e-12);
}

TEST(LiveStep, HoldingAJointKeepsItStillWithTheAugmentedMethodAndChecksTheIndex) {
  RedundancyProblem problem = prrProblem(Method::Augmented);
  problem.tasks.push_back(std::make_shared<OrientationTask>(0.0));
  VelocityResolver resolver(problem.settings);
  Eigen::VectorXd q(3);
  q << 0.1, 0.5, 0.5;
  LiveStepResult result;
  // J_a must stay square and regular: the method solves for every joint and the held one's
  // rate is set to zero.
  liveStep(problem, {}, resolver, {}, Eigen::Vector2d(0.9, 0.6), q, result, 2);
  ASSERT_TRUE(result.ok()) << result.message;
  EXPECT_EQ(result.jointRates[2], 0.0);
  EXPECT_EQ(q[2], 0.5);
  EXPECT_THROW(liveStep(problem, {}, resolver, {}, Eigen::Vector2d(0.9, 0.6), q, result, 3),
               std::invalid_argument);
}

TEST(LiveStep, KeepsThePostureWhenTheStepFails) {
  const RedundancyProblem problem = prrProblem(Method::DampedLeastSquares);
  VelocityResolver resolver(problem.settings);
  Eigen::VectorXd q(3);
  q << 0.1, 0.5, 0.5;
  const Eigen::VectorXd before = q;
  LiveStepResult result;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  liveStep(problem, {}, resolver, {}, Eigen::Vector2d(nan, 0.0), q, result);
  EXPECT_FALSE(result.ok());
  EXPECT_FALSE(result.message.empty());
  EXPECT_EQ(q, before);
  EXPECT_TRUE(result.jointRates.allFinite());
}

TEST(LiveStep, GuardedLinkStaysOutOfTheObstacle) {
  RedundancyProblem problem = prrProblem(Method::ConfigurationControl);
  problem.settings.mainWeights = Eigen::Vector2d::Ones();
  problem.settings.dampingWeights = Eigen::Vector3d::Constant(0.1);
  Obstacle obstacle;
  obstacle.centre = Eigen::Vector2d(0.6, 0.0);
  obstacle.radius = 0.15;
  obstacle.links = {1};
  const std::vector<Obstacle> obstacles{obstacle};
  problem.tasks.push_back(
      std::make_shared<ObstacleAvoidanceTask>(1000.0, CriticalPointRule::ClampToLink));
  VelocityResolver resolver(problem.settings);
  Eigen::VectorXd q(3);
  q << 0.0, 0.5, 0.5;
  LiveStepResult result;
  double closest = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 600; ++k) {
    liveStep(problem, obstacles, resolver, {}, Eigen::Vector2d(1.15, 0.15), q, result);
    ASSERT_TRUE(result.ok()) << result.message;
    closest = std::min(
        closest,
        criticalPoint(problem.model, q, 1, obstacle, CriticalPointRule::ClampToLink).distance);
  }
  // The task holds the link near the surface of influence once it has entered it.
  EXPECT_GT(closest, 0.13);
  const Eigen::VectorXd x = forwardKinematics(problem.model, q, problem.space);
  EXPECT_LT((x - Eigen::Vector2d(1.15, 0.15)).norm(), 1e-3);
}

// The book's task only stops the approach (d-dot = 0 inside the surface of influence); the
// recovery gain asks for d-dot = k_r (r_o - d), so a link dropped into the SOI is pushed out.
TEST(LiveStep, RecoveryGainPushesALinkOutOfTheSurfaceOfInfluence) {
  const auto distanceAfter = [](double recoveryGain) {
    RedundancyProblem problem = prrProblem(Method::ConfigurationControl);
    problem.settings.mainWeights = Eigen::Vector2d::Ones();
    problem.settings.dampingWeights = Eigen::Vector3d::Constant(0.1);
    Eigen::VectorXd q(3);
    q << 0.0, 0.5, 0.5;
    // An obstacle 5 cm from the middle of link 2, well inside its 0.15 m surface of influence.
    const Eigen::Matrix2Xd points = framePoints(problem.model, q);
    const Eigen::Vector2d along = (points.col(2) - points.col(1)).normalized();
    Obstacle obstacle;
    obstacle.centre = 0.5 * (points.col(1) + points.col(2)) +
                      0.05 * Eigen::Vector2d(along.y(), -along.x());  // below the link
    obstacle.radius = 0.15;
    obstacle.links = {1};
    const std::vector<Obstacle> obstacles{obstacle};
    problem.tasks.push_back(std::make_shared<ObstacleAvoidanceTask>(
        1000.0, CriticalPointRule::ClampToLink, recoveryGain));
    VelocityResolver resolver(problem.settings);
    const Eigen::VectorXd target = forwardKinematics(problem.model, q, problem.space);
    LiveStepResult result;
    for (int k = 0; k < 240; ++k)
      liveStep(problem, obstacles, resolver, {}, target, q, result);
    return criticalPoint(problem.model, q, 1, obstacle, CriticalPointRule::ClampToLink).distance;
  };
  EXPECT_NEAR(distanceAfter(0.0), 0.05, 5e-3) << "the book's task holds the distance";
  EXPECT_GT(distanceAfter(2.0), 0.145) << "four seconds at k_r = 2/s close the gap to 0.15 m";
}

TEST(LiveStep, RefusesBadOptionsAndSizes) {
  const RedundancyProblem problem = prrProblem(Method::DampedLeastSquares);
  VelocityResolver resolver(problem.settings);
  Eigen::VectorXd q = Eigen::Vector3d(0.0, 0.5, 0.5);
  LiveStepResult result;
  LiveStepOptions options;
  options.gain = 0.0;
  EXPECT_THROW(checkLiveStepOptions(options), std::invalid_argument);
  EXPECT_THROW(liveStep(problem, {}, resolver, {}, Eigen::Vector3d::Zero(), q, result),
               std::invalid_argument);
}

}  // namespace
}  // namespace redlab
