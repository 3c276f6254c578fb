// A joint's activation buffer (tau_i of Eq. 2.74) against its range: each buffer is measured
// inward from its limit, so with two limits at most half the range may be buffer, or the two
// overlap and the limit task is active at every posture.

#include <gtest/gtest.h>

#include <limits>
#include <string>

#include "redlab/kinematics/arm_model.h"

namespace redlab {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

TEST(LimitBuffer, AtMostHalfATwoSidedRange) {
  EXPECT_EQ(limitsProblem(JointLimits{-0.1, 0.1, 0.02}), "");
  EXPECT_EQ(limitsProblem(JointLimits{-0.1, 0.1, 0.1}), "") << "the two buffers just meet";
  const std::string tooWide = limitsProblem(JointLimits{-0.1, 0.1, 5.0});
  EXPECT_NE(tooWide.find("buffer 5 is more than half the range 0.2"), std::string::npos) << tooWide;
  EXPECT_NE(tooWide.find("at most 0.1"), std::string::npos) << tooWide;
  EXPECT_NE(limitsProblem(JointLimits{-0.1, 0.1, 0.1000001}), "");
}

TEST(LimitBuffer, OneSidedLimitsHaveNoOtherBufferToOverlap) {
  // Example 2.7: only q2max = 0.1 rad; a buffer of any finite width is one band below it.
  EXPECT_EQ(limitsProblem(JointLimits{-kInfinity, 0.1, 5.0}), "");
  EXPECT_EQ(limitsProblem(JointLimits{-0.3, kInfinity, 5.0}), "");
}

TEST(LimitBuffer, TheArmCheckNamesTheJoint) {
  ArmModel arm = prrArm();
  arm.joints[2].limits = JointLimits{-0.1, 0.1, 5.0};
  const std::string problem = validateArmModel(arm);
  EXPECT_EQ(problem.rfind("joint 3: buffer 5 is more than half the range", 0), 0u) << problem;
  arm.joints[2].limits = JointLimits{-0.1, 0.1, 0.05};
  EXPECT_EQ(validateArmModel(arm), "");
  // The older rules keep their words.
  arm.joints[1].limits = JointLimits{1.0, -1.0, 0.0};
  EXPECT_EQ(validateArmModel(arm), "joint 2: lower limit is greater than upper limit");
}

}  // namespace
}  // namespace redlab
