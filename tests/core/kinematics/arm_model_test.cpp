// The arm model's own rules: the degree of redundancy r = n - m, the checks of a model
// (lengths, limits, finite numbers) and of a posture, which every kinematics function applies.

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
using samples::posture;

TEST(DegreeOfRedundancy, PrrArmIsRedundantByOneForThePositionTask) {
  // Example 2.1 (a): n = 3, m = 2, r = 1.
  EXPECT_EQ(degreeOfRedundancy(prrArm(), TaskSpace::Position), 1);
  EXPECT_EQ(degreeOfRedundancy(prrArm(), TaskSpace::PositionOrientation), 0);
}

TEST(DegreeOfRedundancy, IsJointCountMinusTaskDimension) {
  for (int n = 1; n <= 30; ++n) {
    const ArmModel arm = samples::randomArm(seedFor(n), n);
    EXPECT_EQ(degreeOfRedundancy(arm, TaskSpace::Position), n - 2);
    EXPECT_EQ(degreeOfRedundancy(arm, TaskSpace::PositionOrientation), n - 3);
  }
}

TEST(ValidateArmModel, AcceptsPresetsAndRandomArms) {
  EXPECT_EQ(validateArmModel(prrArm()), "");
  EXPECT_EQ(validateArmModel(rrpArm()), "");
  for (int n = 3; n <= 30; ++n)
    EXPECT_EQ(validateArmModel(samples::randomArm(seedFor(n), n)), "");
}

TEST(ValidateArmModel, AcceptsEqualLimits) {
  ArmModel arm = prrArm();
  arm.joints[1].limits = JointLimits{0.3, 0.3};
  EXPECT_EQ(validateArmModel(arm), "");
}

TEST(ValidateArmModel, ReportsANegativeLengthWithTheJoint) {
  ArmModel arm = prrArm();
  arm.joints[2].length = -0.1;
  const std::string message = validateArmModel(arm);
  EXPECT_NE(message.find("joint 3"), std::string::npos) << message;
  EXPECT_NE(message.find("negative"), std::string::npos) << message;
}

TEST(ValidateArmModel, ReportsLowerLimitAboveUpperLimit) {
  ArmModel arm = prrArm();
  arm.joints[1].limits = JointLimits{0.2, -0.2};
  const std::string message = validateArmModel(arm);
  EXPECT_NE(message.find("joint 2"), std::string::npos) << message;
  EXPECT_NE(message.find("lower limit"), std::string::npos) << message;
}

TEST(ValidateArmModel, ReportsNonFiniteNumbersAndAnEmptyArm) {
  ArmModel arm = prrArm();
  arm.joints[0].length = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(validateArmModel(arm), "");
  arm = prrArm();
  arm.joints[0].limits = JointLimits{std::numeric_limits<double>::quiet_NaN(), 1.0};
  EXPECT_NE(validateArmModel(arm), "");
  EXPECT_NE(validateArmModel(ArmModel{}), "");
}

TEST(CheckPosture, AcceptsAFiniteVectorOfTheRightSize) {
  EXPECT_NO_THROW(checkPosture(prrArm(), posture(0.25, 0.1, -0.2)));
}

TEST(CheckPosture, ThrowsForTheWrongSize) {
  const ArmModel arm = prrArm();
  EXPECT_THROW(checkPosture(arm, Eigen::VectorXd::Zero(2)), std::invalid_argument);
  EXPECT_THROW(checkPosture(arm, Eigen::VectorXd::Zero(4)), std::invalid_argument);
  EXPECT_THROW(checkPosture(arm, Eigen::VectorXd()), std::invalid_argument);
}

TEST(CheckPosture, ThrowsForNaNOrInfinity) {
  const ArmModel arm = prrArm();
  EXPECT_THROW(checkPosture(arm, posture(0.0, std::nan(""), 0.0)), std::invalid_argument);
  EXPECT_THROW(checkPosture(arm, posture(std::numeric_limits<double>::infinity(), 0.0, 0.0)),
               std::invalid_argument);
}

TEST(CheckPosture, FindsANonFiniteEntryAnywhereAndAcceptsEveryFiniteOne) {
  // The test reads exponent bits, so the edge cases of the encoding are worth a look: every
  // position in arms of 1 to 9 joints, NaN of either sign and both infinities against the
  // largest, smallest, subnormal and signed-zero finite values.
  using limits = std::numeric_limits<double>;
  const double notFinite[] = {limits::quiet_NaN(), -limits::quiet_NaN(), limits::infinity(),
                              -limits::infinity()};
  const double finite[] = {limits::max(),
                           limits::lowest(),
                           limits::min(),
                           limits::denorm_min(),
                           -limits::denorm_min(),
                           -0.0,
                           1.0};
  for (int n = 1; n <= 9; ++n) {
    const ArmModel arm = samples::randomRevoluteArm(static_cast<std::uint32_t>(n), n);
    for (int at = 0; at < n; ++at) {
      for (double value : notFinite) {
        Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.25);
        q[at] = value;
        EXPECT_THROW(checkPosture(arm, q), std::invalid_argument) << n << " joints, at " << at;
      }
      for (double value : finite) {
        Eigen::VectorXd q = Eigen::VectorXd::Constant(n, 0.25);
        q[at] = value;
        EXPECT_NO_THROW(checkPosture(arm, q)) << n << " joints, " << value << " at " << at;
      }
    }
  }
}

TEST(CheckPosture, GuardsEveryKinematicsFunction) {
  const ArmModel arm = prrArm();
  const Eigen::VectorXd wrong = Eigen::VectorXd::Zero(2);
  const Eigen::VectorXd notFinite = posture(0.0, std::nan(""), 0.0);
  for (const Eigen::VectorXd& q : {wrong, notFinite}) {
    EXPECT_THROW(forwardKinematics(arm, q), std::invalid_argument);
    EXPECT_THROW(endEffectorJacobian(arm, q), std::invalid_argument);
    EXPECT_THROW(framePoints(arm, q), std::invalid_argument);
    EXPECT_THROW(framePointJacobian(arm, q, 1), std::invalid_argument);
    EXPECT_THROW(linkPointJacobian(arm, q, 1, 0.2), std::invalid_argument);
    EXPECT_THROW(linkAngle(arm, q, 1), std::invalid_argument);
  }
}

}  // namespace
}  // namespace redlab
