// Building an arm, the parts the arm editor asks of the core beside the presets: which preset an
// arm is (by its joints' types and lengths, whatever the scene's limits), and a joint turned
// between R and P, which takes the new type's default limits (a limit of 2 rad is not one of
// 2 m) with q_i clamped into them, as the arm edit then applies it.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "redlab/session/arm_editing.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::shippedScenario;

const ArmPreset& preset(const std::string& key) {
  for (const ArmPreset& p : armPresets())
    if (p.key == key)
      return p;
  throw std::invalid_argument("no preset " + key);
}

bool inside(const JointLimits& limits, double q) {
  return q >= limits.lower && q <= limits.upper;
}

TEST(MatchingPreset, EveryPresetIsItselfAndTheBooksArmsAreTheirPresets) {
  for (const ArmPreset& p : armPresets()) {
    SCOPED_TRACE(p.key);
    ASSERT_EQ(matchingPreset(p.arm), &p);
    // The limits are the scene's: none at all is still the same arm.
    ArmModel free = p.arm;
    for (Joint& joint : free.joints)
      joint.limits.reset();
    EXPECT_EQ(matchingPreset(free), &p);
  }
  // Example 2.7 limits joint 2 of the PRR arm of Example 2.1; Problem 2.1 is the RRP arm.
  EXPECT_EQ(matchingPreset(shippedScenario("example-2.7").problem.model), &preset("PRR"));
  EXPECT_EQ(matchingPreset(shippedScenario("problem-2.1").problem.model), &preset("RRP"));
}

TEST(MatchingPreset, AnotherLengthTypeOrJointCountIsNoPreset) {
  ArmModel longer = preset("3R").arm;
  longer.joints[2].length += 0.01;
  EXPECT_EQ(matchingPreset(longer), nullptr);
  ArmModel retyped = preset("PRR").arm;
  retyped.joints[2].type = JointType::Prismatic;
  EXPECT_EQ(matchingPreset(retyped), nullptr);
  ArmModel shorter = preset("4R").arm;
  shorter.joints.pop_back();
  EXPECT_EQ(matchingPreset(shorter), nullptr) << "three of the 4R's links are not the 3R";
}

TEST(JointTypeChange, EachTypesDefaultsAreAValidRangeWithABuffer) {
  for (JointType type : {JointType::Revolute, JointType::Prismatic}) {
    const JointLimits limits = defaultJointLimits(type);
    EXPECT_TRUE(limits.twoSided());
    EXPECT_LT(limits.lower, 0.0);
    EXPECT_GT(limits.upper, 0.0);
    EXPECT_GT(limits.buffer, 0.0);
    EXPECT_LE(2.0 * limits.buffer, limits.range()) << "buffer zones that do not overlap";
  }
  // A slide no longer than the presets' longest reach, so that its gauge stays on the canvas.
  double reach = 0.0;
  for (const ArmPreset& p : armPresets())
    reach = std::max(reach, p.arm.totalLength());
  EXPECT_LE(defaultJointLimits(JointType::Prismatic).range(), reach);
}

TEST(JointTypeChange, RToPResetsTheLimitsInMetresAndClampsQ) {
  const ArmPreset& prr = preset("PRR");
  Eigen::VectorXd q = prr.posture;
  q[2] = 1.8;  // rad, inside the R joint's +-2.6 and outside P's default
  const JointTypeChange change = changeJointType(prr.arm, q, 2, JointType::Prismatic);
  const Joint& joint = change.arm.joints[2];
  EXPECT_EQ(joint.type, JointType::Prismatic);
  ASSERT_TRUE(joint.limits.has_value());
  const JointLimits defaults = defaultJointLimits(JointType::Prismatic);
  EXPECT_EQ(joint.limits->lower, defaults.lower);
  EXPECT_EQ(joint.limits->upper, defaults.upper);
  EXPECT_EQ(joint.limits->buffer, defaults.buffer);
  EXPECT_TRUE(inside(*joint.limits, change.posture[2]));
  EXPECT_EQ(change.posture[2], defaults.upper) << "clamped to the nearer limit";
  EXPECT_EQ(change.posture, postureForArm(q, change.arm)) << "as the arm edit clamps it";
  // The other joints and the rest of the arm are as they were.
  for (int i : {0, 1}) {
    EXPECT_EQ(change.arm.joints[i].type, prr.arm.joints[i].type);
    EXPECT_EQ(change.posture[i], q[i]);
  }
  EXPECT_EQ(joint.length, prr.arm.joints[2].length);
  EXPECT_EQ(validateArmModel(change.arm), "");
  // The note names the joint, its new type and unit, and the clamp.
  EXPECT_NE(change.note.find("q3 is now P"), std::string::npos) << change.note;
  EXPECT_NE(change.note.find(" m"), std::string::npos) << change.note;
  EXPECT_NE(change.note.find("clamped"), std::string::npos) << change.note;
}

TEST(JointTypeChange, PToRResetsTheLimitsInRadiansAndSaysNoClampWhenQIsInside) {
  const ArmPreset& prr = preset("PRR");
  const JointTypeChange change = changeJointType(prr.arm, prr.posture, 0, JointType::Revolute);
  EXPECT_EQ(change.arm.joints[0].type, JointType::Revolute);
  const JointLimits defaults = defaultJointLimits(JointType::Revolute);
  EXPECT_EQ(change.arm.joints[0].limits->upper, defaults.upper);
  ASSERT_TRUE(inside(defaults, prr.posture[0]));
  EXPECT_EQ(change.posture, prr.posture);
  EXPECT_NE(change.note.find("q1 is now R"), std::string::npos) << change.note;
  EXPECT_NE(change.note.find("rad"), std::string::npos) << change.note;
  EXPECT_EQ(change.note.find("clamped"), std::string::npos) << change.note;
}

TEST(JointTypeChange, TheSameTypeChangesNothingAndABadJointIsRefused) {
  const ArmPreset& rrp = preset("RRP");
  const JointTypeChange same = changeJointType(rrp.arm, rrp.posture, 1, JointType::Revolute);
  EXPECT_TRUE(same.note.empty());
  EXPECT_EQ(same.arm.joints[1].limits->upper, rrp.arm.joints[1].limits->upper);
  EXPECT_THROW(changeJointType(rrp.arm, rrp.posture, 3, JointType::Prismatic), std::out_of_range);
  EXPECT_THROW(changeJointType(rrp.arm, Eigen::VectorXd::Zero(2), 0, JointType::Prismatic),
               std::out_of_range);
}

TEST(JointTypeChange, TheSessionsArmEditTakesTheChangeWithBothPosturesInside) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{newScenario(preset("3R"))}).ok());
  Eigen::VectorXd q = session.posture();
  q[1] = 1.5;
  ASSERT_TRUE(session.apply(edit::SetPosture{q}).ok());
  const JointTypeChange change =
      changeJointType(session.model(), session.posture(), 1, JointType::Prismatic);
  ASSERT_TRUE(session.apply(edit::SetArm{change.arm}).ok());
  EXPECT_EQ(session.posture()[1], change.posture[1]);
  const JointLimits& limits = *session.model().joints[1].limits;
  EXPECT_TRUE(inside(limits, session.scenario().plan.initialPosture[1]));
}

}  // namespace
}  // namespace redlab
