// The orientation task of Example 2.3 (OrientationTask): phi = the sum of the revolute angles,
// so J_c = d phi / dq has a 1 for every revolute joint and a 0 for every prismatic one
// ([0 1 1] for the PRR arm, Eq. 2.38). J_c is compared with finite differences of phi(q), both
// as the core computes phi and as the direction of the last link drawn from the frame points.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/environment/environment.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/additional_task.h"
#include "redlab/methods/tasks/task_block.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::matricesNear;

/// Direction angle of the last link, read from the frame points (not from the joint angles).
double lastLinkDirection(const ArmModel& arm, const Eigen::VectorXd& q) {
  const Eigen::Matrix2Xd points = framePoints(arm, q);
  const Eigen::Vector2d link = points.col(arm.dof()) - points.col(arm.dof() - 1);
  return std::atan2(link.y(), link.x());
}

/// Central differences of an angle-valued function, with each difference wrapped to
/// (-pi, pi] so that a jump of 2 pi in atan2 does not show.
template <typename Angle>
Eigen::RowVectorXd angleGradient(Angle&& angle, const Eigen::VectorXd& q, double h = 1e-6) {
  Eigen::RowVectorXd gradient(q.size());
  for (Eigen::Index j = 0; j < q.size(); ++j) {
    Eigen::VectorXd plus = q;
    Eigen::VectorXd minus = q;
    plus[j] += h;
    minus[j] -= h;
    gradient[j] = std::remainder(angle(plus) - angle(minus), 2 * kPi) / (2 * h);
  }
  return gradient;
}

Eigen::RowVectorXd orientationJacobian(const ArmModel& arm, const Eigen::VectorXd& q) {
  TaskBlock block;
  OrientationTask(0.0).evaluate(arm, q, Environment{}, block);
  return block.jacobian;
}

TEST(OrientationTask, JacobianIsEq2_38ForThePresets) {
  const Eigen::Vector3d q(0.25, kPi / 12, kPi / 3);
  EXPECT_TRUE(matricesNear(orientationJacobian(prrArm(), q), Eigen::RowVector3d(0, 1, 1), 0.0));
  EXPECT_TRUE(matricesNear(orientationJacobian(rrpArm(), q), Eigen::RowVector3d(1, 1, 0), 0.0));
}

TEST(OrientationTask, JacobianIsOneForRevoluteAndZeroForPrismaticJoints) {
  for (int n = 1; n <= 12; ++n) {
    const std::uint32_t seed = 300u + static_cast<std::uint32_t>(n);
    const ArmModel arm = samples::randomArm(seed, n);
    SCOPED_TRACE(arm.name + ", n = " + std::to_string(n));
    const Eigen::RowVectorXd jc = orientationJacobian(arm, samples::randomPosture(arm, seed));
    ASSERT_EQ(jc.size(), n);
    for (int j = 0; j < n; ++j)
      EXPECT_EQ(jc[j], arm.joints[j].type == JointType::Revolute ? 1.0 : 0.0) << "joint " << j;
    EXPECT_EQ(jc.sum(), arm.revoluteCount());
  }
}

TEST(OrientationTask, JacobianMatchesFiniteDifferencesOfPhi) {
  std::vector<std::pair<ArmModel, Eigen::VectorXd>> cases = {
      {prrArm(), Eigen::Vector3d(0.25, kPi / 12, kPi / 3)},
      {rrpArm(), Eigen::Vector3d(0.4, -2.5, 0.1)}};
  for (int n : {2, 3, 5, 9, 20}) {
    const std::uint32_t seed = 400u + static_cast<std::uint32_t>(n);
    const ArmModel arm = samples::randomArm(seed, n);
    cases.emplace_back(arm, samples::randomPosture(arm, seed));
  }
  for (const auto& [arm, q] : cases) {
    SCOPED_TRACE(arm.name);
    const Eigen::RowVectorXd jc = orientationJacobian(arm, q);
    const auto phi = [&arm = arm](const Eigen::VectorXd& p) {
      return endEffectorOrientation(arm, p);
    };
    const auto direction = [&arm = arm](const Eigen::VectorXd& p) {
      return lastLinkDirection(arm, p);
    };
    EXPECT_TRUE(matricesNear(jc, angleGradient(phi, q), 1e-8));
    EXPECT_TRUE(matricesNear(jc, angleGradient(direction, q), 1e-7));
  }
}

TEST(OrientationTask, IsOneRowWithTheGivenRateAndWeightAtAnyPosture) {
  const ArmModel arm = prrArm();
  const OrientationTask task(-0.3, 4.0);
  EXPECT_EQ(task.name(), "orientation");
  EXPECT_EQ(task.rowCount(arm, Environment{}), 1);
  std::mt19937 rng(5);
  TaskBlock block;
  for (int k = 0; k < 5; ++k) {
    task.evaluate(arm, samples::randomPosture(arm, rng), Environment{}, block);
    EXPECT_EQ(block.name, "orientation");
    ASSERT_EQ(block.rows(), 1);
    EXPECT_EQ(block.desiredRate[0], -0.3);
    EXPECT_EQ(block.weights[0], 4.0);
    EXPECT_NO_THROW(checkTaskBlock(block, arm.dof()));
  }
}

TEST(OrientationTask, ReusesABlockOfTheRightSizeAndResizesAnyOther) {
  const ArmModel arm = samples::randomArm(17, 6);
  const Eigen::VectorXd q = samples::randomPosture(arm, 17u);
  const OrientationTask task(0.2);
  TaskBlock fresh;
  task.evaluate(arm, q, Environment{}, fresh);

  TaskBlock sameSize;
  sameSize.jacobian = Eigen::MatrixXd::Constant(1, 6, 5.0);
  sameSize.desiredRate = Eigen::VectorXd::Constant(1, 9.0);
  sameSize.weights = Eigen::VectorXd::Constant(1, 9.0);
  const double* storage = sameSize.jacobian.data();
  task.evaluate(arm, q, Environment{}, sameSize);
  EXPECT_EQ(sameSize.jacobian.data(), storage);

  TaskBlock otherSize;
  otherSize.resize(3, 2);
  task.evaluate(arm, q, Environment{}, otherSize);
  for (const TaskBlock* block : {&sameSize, &otherSize}) {
    EXPECT_TRUE(matricesNear(block->jacobian, fresh.jacobian, 0.0));
    EXPECT_TRUE(matricesNear(block->desiredRate, fresh.desiredRate, 0.0));
    EXPECT_TRUE(matricesNear(block->weights, fresh.weights, 0.0));
  }
}

TEST(OrientationTask, RejectsANonFiniteRateOrABadWeight) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(OrientationTask{nan}, std::invalid_argument);
  EXPECT_THROW(OrientationTask{inf}, std::invalid_argument);
  EXPECT_THROW(OrientationTask(0.1, -1.0), std::invalid_argument);
  EXPECT_THROW(OrientationTask(0.1, nan), std::invalid_argument);
  EXPECT_THROW(OrientationTask(0.1, inf), std::invalid_argument);
  EXPECT_NO_THROW(OrientationTask(0.1, 0.0));  // an inactive row is allowed
}

}  // namespace
}  // namespace redlab
