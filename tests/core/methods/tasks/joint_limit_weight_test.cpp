// The joint-limit weight of Eq. 2.74 (jointLimitWeight) and the joint-limit task built from it
// (JointLimitTask, Eq. 2.75-2.77). The reference weight below is Eq. 2.74 written out again,
// branch by branch, so the implementation (which measures the distance to the nearer limit) is
// compared with the book's own case split.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/environment/environment.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/tasks/joint_limit_task.h"
#include "redlab/methods/tasks/task_block.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using samples::matricesNear;

using checks::kInf;

JointLimits limits(double lower, double upper, double buffer) {
  JointLimits l;
  l.lower = lower;
  l.upper = upper;
  l.buffer = buffer;
  return l;
}

/// The cosine blend of Eq. 2.74 at a distance `depth` in [0, tau] inside a limit: W0 at the
/// limit, 0 at the buffer's inner edge.
double blend(double depth, double tau, double w0) {
  return 0.5 * w0 * (1.0 + std::cos(kPi * depth / tau));
}

/// Eq. 2.74 case by case, for buffers that do not overlap (upper - lower >= 2 tau, tau > 0).
double bookWeight(double q, const JointLimits& l, double w0) {
  const double tau = l.buffer;
  if (q < l.lower)
    return w0;
  if (q <= l.lower + tau)
    return blend(q - l.lower, tau, w0);
  if (q < l.upper - tau)
    return 0.0;
  if (q <= l.upper)
    return blend(l.upper - q, tau, w0);
  return w0;
}

/// n + 1 evenly spaced points from a to b.
std::vector<double> grid(double a, double b, int n) {
  std::vector<double> points;
  for (int i = 0; i <= n; ++i)
    points.push_back(a + (b - a) * i / n);
  return points;
}

constexpr double kW0 = 50.0;  // Example 2.7's W_0.

TEST(JointLimitWeight, IsW0BeyondEitherLimit) {
  const JointLimits l = limits(-1.0, 2.0, 0.3);
  for (double q : {-1.0 - 1e-12, -1.5, -100.0, -kInf})
    EXPECT_EQ(jointLimitWeight(q, l, kW0), kW0) << q;
  for (double q : {2.0 + 1e-12, 2.5, 100.0, kInf})
    EXPECT_EQ(jointLimitWeight(q, l, kW0), kW0) << q;
}

TEST(JointLimitWeight, IsZeroInTheFreeMiddle) {
  const JointLimits l = limits(-1.0, 2.0, 0.3);
  for (double q : grid(-0.7 + 1e-9, 1.7 - 1e-9, 200))
    EXPECT_EQ(jointLimitWeight(q, l, kW0), 0.0) << q;
}

TEST(JointLimitWeight, FollowsEq2_74AcrossBothBuffers) {
  for (const JointLimits& l :
       {limits(-1.0, 2.0, 0.3), limits(0.0, 0.1, 0.05), limits(-kPi, kPi, 0.5)}) {
    for (double w0 : {1.0, kW0}) {
      for (double q : grid(l.lower - 0.1, l.upper + 0.1, 997)) {
        EXPECT_NEAR(jointLimitWeight(q, l, w0), bookWeight(q, l, w0), 1e-12 * w0)
            << "q = " << q << " in [" << l.lower << ", " << l.upper << "], tau " << l.buffer;
      }
    }
  }
}

TEST(JointLimitWeight, IsW0AtEachLimitHalfOfItMidBufferAndZeroAtTheInnerEdge) {
  // cos(0) = 1, cos(pi/2) = 0 and cos(pi) = -1 in the blend of Eq. 2.74.
  const JointLimits l = limits(-1.0, 2.0, 0.25);
  EXPECT_DOUBLE_EQ(jointLimitWeight(-1.0, l, kW0), kW0);
  EXPECT_DOUBLE_EQ(jointLimitWeight(2.0, l, kW0), kW0);
  EXPECT_NEAR(jointLimitWeight(-1.0 + 0.125, l, kW0), kW0 / 2, 1e-12);
  EXPECT_NEAR(jointLimitWeight(2.0 - 0.125, l, kW0), kW0 / 2, 1e-12);
  EXPECT_NEAR(jointLimitWeight(-1.0 + 0.25, l, kW0), 0.0, 1e-12);
  EXPECT_NEAR(jointLimitWeight(2.0 - 0.25, l, kW0), 0.0, 1e-12);
}

TEST(JointLimitWeight, RisesMonotonicallyTowardEachLimit) {
  const JointLimits l = limits(-1.0, 2.0, 0.3);
  const std::vector<double> lowerBuffer = grid(-1.0, -0.7, 300);
  for (size_t i = 1; i < lowerBuffer.size(); ++i) {
    EXPECT_LT(jointLimitWeight(lowerBuffer[i], l, kW0),
              jointLimitWeight(lowerBuffer[i - 1], l, kW0))
        << lowerBuffer[i];
  }
  const std::vector<double> upperBuffer = grid(1.7, 2.0, 300);
  for (size_t i = 1; i < upperBuffer.size(); ++i) {
    EXPECT_GT(jointLimitWeight(upperBuffer[i], l, kW0),
              jointLimitWeight(upperBuffer[i - 1], l, kW0))
        << upperBuffer[i];
  }
}

TEST(JointLimitWeight, IsContinuousAtTheLimitsAndAtTheBuffersInnerEdges) {
  // The blend's slope vanishes at both ends of the buffer, so a step h changes the weight by
  // at most W0 (pi h / tau)^2 / 4 there.
  const JointLimits l = limits(-1.0, 2.0, 0.3);
  const double h = 1e-6;
  const double bound = kW0 * std::pow(kPi * h / l.buffer, 2) / 4 + 1e-12;
  for (double edge : {-1.0, -0.7, 1.7, 2.0}) {
    const double at = jointLimitWeight(edge, l, kW0);
    EXPECT_LE(std::abs(jointLimitWeight(edge - h, l, kW0) - at), bound) << edge;
    EXPECT_LE(std::abs(jointLimitWeight(edge + h, l, kW0) - at), bound) << edge;
  }
}

TEST(JointLimitWeight, OneSidedLimitIsEq2_81OfExample2_7) {
  // Only q2max = 0.1 rad with tau = 0.02 rad and W0 = 50: 0 below 0.08, the blend up to 0.1,
  // 50 above (Eq. 2.81). No lower side, however far q goes down.
  const JointLimits upperOnly = limits(-kInf, 0.1, 0.02);
  for (double q : {-1e6, -3.0, 0.0, 0.0799})
    EXPECT_EQ(jointLimitWeight(q, upperOnly, kW0), 0.0) << q;
  for (double q : grid(0.08, 0.1, 40)) {
    EXPECT_NEAR(jointLimitWeight(q, upperOnly, kW0),
                25.0 * (1.0 + std::cos(kPi * (0.1 - q) / 0.02)), 1e-12)
        << q;
  }
  for (double q : {0.1 + 1e-12, 0.2, 1e6})
    EXPECT_EQ(jointLimitWeight(q, upperOnly, kW0), kW0) << q;

  // The mirror image: a lower limit only.
  const JointLimits lowerOnly = limits(-0.1, kInf, 0.02);
  for (double q : grid(-0.2, 0.2, 400)) {
    EXPECT_NEAR(jointLimitWeight(q, lowerOnly, kW0), jointLimitWeight(-q, upperOnly, kW0), 1e-12)
        << q;
  }
  EXPECT_EQ(jointLimitWeight(1e6, lowerOnly, kW0), 0.0);
}

TEST(JointLimitWeight, ZeroBufferIsAJumpFromZeroToW0AtTheLimit) {
  // tau = 0 (allowed by validateArmModel): the blend has no width, so the weight is 0 strictly
  // inside the range and W0 from the limit itself on (the range is closed).
  const JointLimits l = limits(-1.0, 2.0, 0.0);
  for (double q : {-1.0 + 1e-12, -0.5, 0.0, 1.0, 2.0 - 1e-12})
    EXPECT_EQ(jointLimitWeight(q, l, kW0), 0.0) << q;
  for (double q : {-1.0, 2.0, -1.0 - 1e-12, 2.0 + 1e-12, -5.0, 5.0})
    EXPECT_EQ(jointLimitWeight(q, l, kW0), kW0) << q;
  EXPECT_EQ(jointLimitWeight(0.0, limits(-kInf, kInf, 0.0), kW0), 0.0);
}

// Where the buffers overlap (upper - lower < 2 tau), both blends of Eq. 2.74 claim the middle
// of the range and the book does not say which applies. jointLimitWeight blends by the distance
// to the nearer limit, i.e. it takes the larger of the two blends: the weight stays continuous
// and symmetric, falls toward the centre q_c and never reaches 0 there; its minimum is
// W0/2 (1 + cos(pi Delta q / (2 tau))). With Delta q = 2 tau exactly the buffers just touch and
// the minimum is 0 at q_c alone.
TEST(JointLimitWeight, OverlappingBuffersTakeTheNearerLimitsBlend) {
  const JointLimits l = limits(0.0, 1.0, 0.8);
  ASSERT_LT(l.range(), 2 * l.buffer);
  for (double q : grid(0.0, 1.0, 500)) {
    const double lowerBlend = blend(q - l.lower, l.buffer, kW0);
    const double upperBlend = blend(l.upper - q, l.buffer, kW0);
    const double w = jointLimitWeight(q, l, kW0);
    EXPECT_NEAR(w, std::max(lowerBlend, upperBlend), 1e-12) << q;
    EXPECT_NEAR(w, jointLimitWeight(l.lower + l.upper - q, l, kW0), 1e-12) << "symmetry at " << q;
    EXPECT_GT(w, 0.0) << q;
  }
  const double centre = l.centre();
  const double minimum = blend(l.range() / 2, l.buffer, kW0);
  EXPECT_NEAR(jointLimitWeight(centre, l, kW0), minimum, 1e-12);
  for (double h : {1e-3, 1e-6}) {
    EXPECT_GE(jointLimitWeight(centre - h, l, kW0), minimum);
    EXPECT_GE(jointLimitWeight(centre + h, l, kW0), minimum);
    // Continuous: the blend's slope is at most W0 pi / (2 tau).
    EXPECT_LE(jointLimitWeight(centre + h, l, kW0) - minimum, kW0 * kPi / (2 * l.buffer) * h);
  }
  EXPECT_EQ(jointLimitWeight(-1e-12, l, kW0), kW0);
  EXPECT_EQ(jointLimitWeight(1.0 + 1e-12, l, kW0), kW0);

  const JointLimits touching = limits(0.0, 1.0, 0.5);
  EXPECT_NEAR(jointLimitWeight(0.5, touching, kW0), 0.0, 1e-12);
  EXPECT_GT(jointLimitWeight(0.5 - 1e-3, touching, kW0), 0.0);
  EXPECT_GT(jointLimitWeight(0.5 + 1e-3, touching, kW0), 0.0);
}

// --- The task (Eq. 2.75-2.77) ---------------------------------------------------------------

/// A four-joint arm: a two-sided limit, no limit, a one-sided limit and a zero buffer.
ArmModel limitedArm() {
  ArmModel arm;
  arm.name = "limited";
  arm.joints = {
      {JointType::Prismatic, 0.0, limits(-0.5, 0.5, 0.1)},
      {JointType::Revolute, 0.5, std::nullopt},
      {JointType::Revolute, 0.5, limits(-kInf, 0.1, 0.02)},
      {JointType::Revolute, 0.3, limits(-1.0, 1.0, 0.0)},
  };
  return arm;
}

TEST(JointLimitTask, IsZEqualsQWithZeroRatesAndTheWeightOfEachJoint) {
  const ArmModel arm = limitedArm();
  ASSERT_EQ(validateArmModel(arm), "");
  const JointLimitTask task(kW0);
  EXPECT_EQ(task.w0(), kW0);
  EXPECT_EQ(task.rowCount(arm, Environment{}), 4);
  // In the free middle everywhere; in the buffers and at a limit; beyond the limits.
  Eigen::MatrixXd postures(4, 3);
  postures << 0.0, 0.45, -0.6,  //
      0.0, 3.0, -7.0,           //
      0.0, 0.09, 0.2,           //
      0.0, 1.0, -0.3;
  for (Eigen::Index k = 0; k < postures.cols(); ++k) {
    const Eigen::VectorXd q = postures.col(k);
    SCOPED_TRACE(::testing::Message() << "q = " << q.transpose());
    TaskBlock block;
    task.evaluate(arm, q, Environment{}, block);
    EXPECT_EQ(block.name, "joint limits");
    EXPECT_TRUE(matricesNear(block.jacobian, Eigen::Matrix4d::Identity(), 0.0));  // Eq. 2.76
    EXPECT_TRUE(samples::allZero(block.desiredRate));                             // Eq. 2.77
    ASSERT_EQ(block.weights.size(), 4);
    for (int i : {0, 2, 3})
      EXPECT_EQ(block.weights[i], jointLimitWeight(q[i], *arm.joints[i].limits, kW0)) << i;
    EXPECT_EQ(block.weights[1], 0.0) << "a joint without limits is never active";
    EXPECT_NO_THROW(checkTaskBlock(block, arm.dof()));
  }
}

TEST(JointLimitTask, Example2_7WeightsOnlyTheSecondJoint) {
  // The PRR arm with q2max = 0.1 rad, tau_2 = 0.02 rad: W_c = diag(0, W_c22, 0) (Eq. 2.80).
  ArmModel arm = prrArm();
  arm.joints[1].limits = limits(-kInf, 0.1, 0.02);
  const JointLimitTask task(kW0);
  TaskBlock block;
  for (double q2 : {0.0, 0.085, 0.09, 0.1, 0.12}) {
    task.evaluate(arm, Eigen::Vector3d(0.3, q2, -2.0), Environment{}, block);
    const double expected =
        q2 < 0.08 ? 0.0 : (q2 > 0.1 ? kW0 : 25.0 * (1.0 + std::cos(kPi * (0.1 - q2) / 0.02)));
    EXPECT_TRUE(matricesNear(block.weights, Eigen::Vector3d(0.0, expected, 0.0), 1e-12))
        << "q2 = " << q2;
    EXPECT_EQ(block.activeRows(), q2 < 0.08 ? 0 : 1) << "q2 = " << q2;
  }
}

TEST(JointLimitTask, OverwritesAStaleBlockAndReusesItsStorage) {
  const ArmModel arm = limitedArm();
  const JointLimitTask task(kW0);
  Eigen::VectorXd q(4);
  q << 0.45, 0.0, 0.09, 1.0;
  TaskBlock fresh;
  task.evaluate(arm, q, Environment{}, fresh);

  TaskBlock wrongSize;
  wrongSize.name = "stale";
  wrongSize.jacobian = Eigen::MatrixXd::Constant(2, 7, 3.0);
  wrongSize.desiredRate = Eigen::VectorXd::Constant(2, 1.0);
  wrongSize.weights = Eigen::VectorXd::Constant(2, 9.0);
  task.evaluate(arm, q, Environment{}, wrongSize);

  TaskBlock sameSize;
  sameSize.jacobian = Eigen::MatrixXd::Constant(4, 4, 3.0);
  sameSize.desiredRate = Eigen::VectorXd::Constant(4, 1.0);
  sameSize.weights = Eigen::VectorXd::Constant(4, 9.0);
  const double* storage = sameSize.jacobian.data();
  task.evaluate(arm, q, Environment{}, sameSize);
  EXPECT_EQ(sameSize.jacobian.data(), storage);

  for (const TaskBlock* block : {&wrongSize, &sameSize}) {
    EXPECT_EQ(block->name, fresh.name);
    EXPECT_TRUE(matricesNear(block->jacobian, fresh.jacobian, 0.0));
    EXPECT_TRUE(matricesNear(block->desiredRate, fresh.desiredRate, 0.0));
    EXPECT_TRUE(matricesNear(block->weights, fresh.weights, 0.0));
  }
}

TEST(JointLimitTask, RejectsAW0ThatIsNotPositive) {
  for (double w0 : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), kInf})
    EXPECT_THROW(JointLimitTask{w0}, std::invalid_argument) << w0;
}

}  // namespace
}  // namespace redlab
