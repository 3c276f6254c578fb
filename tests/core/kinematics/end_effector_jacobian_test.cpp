// The end-effector Jacobian J_e (Eq. 2.14) of any planar chain against central differences of
// the forward kinematics, in the position and the pose task space.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "kinematics_checks.h"
#include "matrix_assertions.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "sample_arms.h"

namespace redlab {
namespace {

using namespace kinematics_checks;
using samples::centralDifference;
using samples::matricesNear;

void expectJacobianMatchesDifferences(TaskSpace space) {
  for (int n : jointCounts()) {
    SCOPED_TRACE("n = " + std::to_string(n));
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n) + 2);
    const Eigen::MatrixXd analytic = endEffectorJacobian(arm, q, space);
    ASSERT_EQ(analytic.rows(), taskDimension(space));
    ASSERT_EQ(analytic.cols(), n);
    const Eigen::MatrixXd numeric = centralDifference(
        [&](const Eigen::VectorXd& x) { return forwardKinematics(arm, x, space); }, q, kStep);
    EXPECT_TRUE(matricesNear(analytic, numeric, differenceTolerance(analytic)));
  }
}

TEST(EndEffectorJacobian, PositionMatchesCentralDifferences) {
  expectJacobianMatchesDifferences(TaskSpace::Position);
}

TEST(EndEffectorJacobian, PositionOrientationMatchesCentralDifferences) {
  expectJacobianMatchesDifferences(TaskSpace::PositionOrientation);
}

TEST(EndEffectorJacobian, OrientationRowCountsRevoluteJointsOnly) {
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    const Eigen::MatrixXd jacobian = endEffectorJacobian(arm, q, TaskSpace::PositionOrientation);
    for (int j = 0; j < n; ++j)
      EXPECT_EQ(jacobian(2, j), arm.joints[j].type == JointType::Revolute ? 1.0 : 0.0);
  }
}

TEST(EndEffectorJacobian, PositionRowsAreTheSameInBothTaskSpaces) {
  for (int n = 3; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seedFor(n));
    EXPECT_TRUE(matricesNear(endEffectorJacobian(arm, q, TaskSpace::PositionOrientation).topRows(2),
                             endEffectorJacobian(arm, q, TaskSpace::Position), 0.0));
  }
}

TEST(EndEffectorJacobian, OutputFormOverwritesAMatrixOfAnotherSize) {
  const ArmModel arm = samples::randomArm(11, 12);
  const Eigen::VectorXd q = samples::randomPosture(arm, 11);
  Eigen::MatrixXd jacobian = Eigen::MatrixXd::Constant(5, 4, 42.0);
  endEffectorJacobian(arm, q, TaskSpace::PositionOrientation, jacobian);
  EXPECT_TRUE(
      matricesNear(jacobian, endEffectorJacobian(arm, q, TaskSpace::PositionOrientation), 0.0));
  // A second call into the now correctly sized matrix gives the same again.
  endEffectorJacobian(arm, q, TaskSpace::PositionOrientation, jacobian);
  EXPECT_TRUE(
      matricesNear(jacobian, endEffectorJacobian(arm, q, TaskSpace::PositionOrientation), 0.0));
}

}  // namespace
}  // namespace redlab
