// The joint positions as an additional task (JointPositionTask): z = q, so J_c = I
// (Eq. 2.75-2.76), with zero desired rates (Eq. 2.77) and unit weights unless given per joint.

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/environment/environment.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/tasks/additional_task.h"
#include "redlab/methods/tasks/task_block.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using samples::matricesNear;

TEST(JointPositionTask, DefaultsAreJcEqualsIZeroRatesAndUnitWeights) {
  const JointPositionTask task;
  EXPECT_EQ(task.name(), "joint positions");
  for (int n : {1, 3, 8, 25}) {
    const std::uint32_t seed = 600u + static_cast<std::uint32_t>(n);
    const ArmModel arm = samples::randomArm(seed, n);
    SCOPED_TRACE(arm.name + ", n = " + std::to_string(n));
    EXPECT_EQ(task.rowCount(arm, Environment{}), n);
    TaskBlock block;
    task.evaluate(arm, samples::randomPosture(arm, seed), Environment{}, block);
    EXPECT_EQ(block.name, "joint positions");
    EXPECT_TRUE(matricesNear(block.jacobian, Eigen::MatrixXd::Identity(n, n), 0.0));
    EXPECT_TRUE(samples::allZero(block.desiredRate));
    EXPECT_TRUE(matricesNear(block.weights, Eigen::VectorXd::Ones(n), 0.0));
    EXPECT_NO_THROW(checkTaskBlock(block, n));
  }
}

TEST(JointPositionTask, UsesTheGivenRatesAndWeightsPerJoint) {
  const ArmModel arm = prrArm();
  const Eigen::Vector3d rates(0.1, -0.2, 0.0);
  const Eigen::Vector3d weights(0.0, 3.0, 0.5);
  TaskBlock block;
  JointPositionTask(rates, weights).evaluate(arm, Eigen::Vector3d::Zero(), Environment{}, block);
  EXPECT_TRUE(matricesNear(block.jacobian, Eigen::Matrix3d::Identity(), 0.0));
  EXPECT_TRUE(matricesNear(block.desiredRate, rates, 0.0));
  EXPECT_TRUE(matricesNear(block.weights, weights, 0.0));
  EXPECT_EQ(block.activeRows(), 2);

  // Either vector may be left empty for its default.
  JointPositionTask(rates).evaluate(arm, Eigen::Vector3d::Zero(), Environment{}, block);
  EXPECT_TRUE(matricesNear(block.desiredRate, rates, 0.0));
  EXPECT_TRUE(matricesNear(block.weights, Eigen::Vector3d::Ones(), 0.0));
  JointPositionTask(Eigen::VectorXd(), weights)
      .evaluate(arm, Eigen::Vector3d::Zero(), Environment{}, block);
  EXPECT_TRUE(samples::allZero(block.desiredRate));
  EXPECT_TRUE(matricesNear(block.weights, weights, 0.0));
}

TEST(JointPositionTask, VectorsOfTheWrongLengthThrowWhenEvaluated) {
  const ArmModel arm = prrArm();
  TaskBlock block;
  for (const JointPositionTask& task :
       {JointPositionTask(Eigen::Vector2d(0.1, 0.2)),
        JointPositionTask({}, Eigen::Vector4d::Ones()),
        JointPositionTask(Eigen::Vector3d::Zero(), Eigen::Vector2d::Ones())}) {
    EXPECT_THROW(task.evaluate(arm, Eigen::Vector3d::Zero(), Environment{}, block),
                 std::invalid_argument);
  }
}

TEST(JointPositionTask, RejectsNonFiniteRatesAndNegativeOrNonFiniteWeights) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(JointPositionTask(Eigen::Vector2d(0.0, nan)), std::invalid_argument);
  EXPECT_THROW(JointPositionTask(Eigen::Vector2d(inf, 0.0)), std::invalid_argument);
  EXPECT_THROW(JointPositionTask({}, Eigen::Vector2d(1.0, -1.0)), std::invalid_argument);
  EXPECT_THROW(JointPositionTask({}, Eigen::Vector2d(1.0, nan)), std::invalid_argument);
  EXPECT_THROW(JointPositionTask({}, Eigen::Vector2d(inf, 1.0)), std::invalid_argument);
  EXPECT_NO_THROW(JointPositionTask({}, Eigen::Vector2d::Zero()));
}

TEST(JointPositionTask, ReusesABlockOfTheRightSize) {
  const ArmModel arm = samples::randomArm(62, 5);
  const Eigen::VectorXd q = samples::randomPosture(arm, 62u);
  TaskBlock block;
  block.jacobian = Eigen::MatrixXd::Constant(5, 5, 2.0);
  block.desiredRate = Eigen::VectorXd::Constant(5, 2.0);
  block.weights = Eigen::VectorXd::Constant(5, 2.0);
  const double* storage = block.jacobian.data();
  JointPositionTask().evaluate(arm, q, Environment{}, block);
  EXPECT_EQ(block.jacobian.data(), storage);
  EXPECT_TRUE(matricesNear(block.jacobian, Eigen::MatrixXd::Identity(5, 5), 0.0));
  EXPECT_TRUE(samples::allZero(block.desiredRate));
}

TEST(JointPositionTask, HoldsOnlyTheListedJointsOneRowEach) {
  const ArmModel arm = samples::randomArm(63, 5);
  const Eigen::VectorXd q = samples::randomPosture(arm, 63u);
  const JointPositionTask task(Eigen::Vector2d(0.3, -0.1), Eigen::Vector2d(2.0, 0.5), {3, 0});
  EXPECT_EQ(task.rowCount(arm, Environment{}), 2);
  TaskBlock block;
  task.evaluate(arm, q, Environment{}, block);
  // Row r of J_c is row joints[r] of I, so J_c q-dot picks those joints' rates in that order.
  Eigen::MatrixXd expected = Eigen::MatrixXd::Zero(2, 5);
  expected(0, 3) = 1.0;
  expected(1, 0) = 1.0;
  EXPECT_TRUE(matricesNear(block.jacobian, expected, 0.0));
  EXPECT_TRUE(matricesNear(block.desiredRate, Eigen::Vector2d(0.3, -0.1), 0.0));
  EXPECT_TRUE(matricesNear(block.weights, Eigen::Vector2d(2.0, 0.5), 0.0));
  EXPECT_NO_THROW(checkTaskBlock(block, 5));
}

TEST(JointPositionTask, RefusesRepeatedNegativeOrMissingJointsAndRowsOfTheWrongSize) {
  EXPECT_THROW(JointPositionTask({}, {}, {1, 1}), std::invalid_argument);
  EXPECT_THROW(JointPositionTask({}, {}, {-1}), std::invalid_argument);
  const ArmModel arm = prrArm();
  TaskBlock block;
  EXPECT_THROW(JointPositionTask({}, {}, {3}).evaluate(arm, Eigen::Vector3d::Zero(), {}, block),
               std::invalid_argument);
  // With one listed joint the rates have one entry, not n.
  EXPECT_THROW(JointPositionTask(Eigen::Vector3d::Zero(), {}, {1})
                   .evaluate(arm, Eigen::Vector3d::Zero(), {}, block),
               std::invalid_argument);
}

}  // namespace
}  // namespace redlab
