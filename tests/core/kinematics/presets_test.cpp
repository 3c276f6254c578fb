// The book's closed forms for the two preset arms: the PRR arm of Example 2.1 (Eq. 2.8-2.10,
// 2.14) and the project's reading of Problem 2.1's RRP arm, and looking a preset up by name.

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
using samples::matricesNear;
using samples::posture;

TEST(PrrPreset, ForwardKinematicsIsEq2_8And2_9) {
  for (const ArmModel& arm : {prrArm(), prrArm(0.3, 0.8)}) {
    const double l2 = arm.joints[1].length;
    const double l3 = arm.joints[2].length;
    for (const Eigen::VectorXd& q : prrPostures()) {
      const Eigen::VectorXd x = forwardKinematics(arm, q);
      ASSERT_EQ(x.size(), 2);
      EXPECT_NEAR(x[0], q[0] + l2 * std::cos(q[1]) + l3 * std::cos(q[1] + q[2]), 1e-14);
      EXPECT_NEAR(x[1], l2 * std::sin(q[1]) + l3 * std::sin(q[1] + q[2]), 1e-14);
    }
  }
}

TEST(PrrPreset, OrientationIsTheSumOfTheRevoluteAngles) {
  const ArmModel arm = prrArm();
  for (const Eigen::VectorXd& q : prrPostures()) {
    const Eigen::VectorXd pose = forwardKinematics(arm, q, TaskSpace::PositionOrientation);
    ASSERT_EQ(pose.size(), 3);
    EXPECT_NEAR(pose[2], q[1] + q[2], 1e-15);
    EXPECT_NEAR(endEffectorOrientation(arm, q), q[1] + q[2], 1e-15);
    EXPECT_TRUE(matricesNear(pose.head(2), forwardKinematics(arm, q), 0.0));
  }
}

TEST(PrrPreset, JacobianIsEq2_14) {
  const ArmModel arm = prrArm();
  const double l2 = 0.5;
  const double l3 = 0.5;
  for (const Eigen::VectorXd& q : prrPostures()) {
    const double s2 = std::sin(q[1]);
    const double c2 = std::cos(q[1]);
    const double s23 = std::sin(q[1] + q[2]);
    const double c23 = std::cos(q[1] + q[2]);
    Eigen::MatrixXd expected(2, 3);
    expected << 1.0, -l2 * s2 - l3 * s23, -l3 * s23,  //
        0.0, l2 * c2 + l3 * c23, l3 * c23;
    EXPECT_TRUE(matricesNear(endEffectorJacobian(arm, q), expected, 1e-14));
  }
}

TEST(RrpPreset, ForwardKinematicsIsTheProjectReadingOfProblem2_1) {
  for (const ArmModel& arm : {rrpArm(), rrpArm(0.7, 0.4, 0.2)}) {
    const double l1 = arm.joints[0].length;
    const double l2 = arm.joints[1].length;
    const double l3 = arm.joints[2].length;
    for (const Eigen::VectorXd& q : {posture(kPi / 12, kPi / 3, 0.25), posture(kPi / 2, 0.0, 0.25),
                                     posture(-1.0, 2.5, -0.1), posture(kPi / 6, kPi / 12, 0.0)}) {
      const Eigen::Vector2d expected =
          l1 * direction(q[0]) + (l2 + l3 + q[2]) * direction(q[0] + q[1]);
      EXPECT_TRUE(matricesNear(forwardKinematics(arm, q), expected, 1e-14));
    }
  }
}

TEST(Presets, LookUpByNameIgnoresCase) {
  ASSERT_TRUE(presetArm("prr").has_value());
  ASSERT_TRUE(presetArm("RrP").has_value());
  EXPECT_EQ(presetArm("prr")->name, "PRR");
  EXPECT_EQ(presetArm("RrP")->name, "RRP");
  EXPECT_FALSE(presetArm("RRR").has_value());
  for (const std::string& name : presetArmNames())
    EXPECT_TRUE(presetArm(name).has_value());
}

}  // namespace
}  // namespace redlab
