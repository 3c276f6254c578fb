// The buffer rule of the arm model (limitsProblem(): at most half a two-sided range) as the
// scenario reader and the app's limit edit apply it, and every shipped scenario within it.

#include <gtest/gtest.h>

#include <string>

#include "redlab/kinematics/arm_model.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/lab_session.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

std::string sceneWithBuffer(const std::string& buffer) {
  return R"({"version": 1, "name": "buffer", "arm": {"joints": [{"type": "P", "length": 0},
      {"type": "R", "length": 0.5}, {"type": "R", "length": 0.5,
      "limits": {"lower": -0.1, "upper": 0.1, "buffer": )" +
         buffer + R"(}}]}, "initial_posture": [0, 0.5, 0.05], "target": [1.25, 0.25],
      "method": {"name": "config"}, "tasks": [{"type": "joint_limits"}]})";
}

TEST(ScenarioBuffer, ABufferOverHalfTheRangeIsRefusedAtItsField) {
  EXPECT_NO_THROW(parseScenario(sceneWithBuffer("0.1"), "<test>"));
  try {
    parseScenario(sceneWithBuffer("5"), "<test>");
    FAIL() << "a buffer of 5 on a range of 0.2 was accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.field(), "arm.joints[2].limits.buffer");
    EXPECT_NE(error.problem().find("more than half the range 0.2"), std::string::npos)
        << error.what();
  }
  // A negative buffer is read as its width first, and then held to the same rule.
  EXPECT_THROW(parseScenario(sceneWithBuffer("-5"), "<test>"), ScenarioError);
}

TEST(ScenarioBuffer, TheAppsLimitEditAppliesTheSameRule) {
  LabSession session;  // the book's PRR arm
  const std::string before = toJson(session.currentScenario());
  const EditOutcome wide = session.apply(edit::SetJointLimits{2, JointLimits{-0.1, 0.1, 5.0}});
  EXPECT_FALSE(wide.ok());
  EXPECT_EQ(wide.error, validateArmModel([] {
              ArmModel arm = prrArm();
              arm.joints[2].limits = JointLimits{-0.1, 0.1, 5.0};
              return arm;
            }()));
  EXPECT_EQ(toJson(session.currentScenario()), before) << "the scene is untouched";
  EXPECT_TRUE(session.apply(edit::SetJointLimits{2, JointLimits{-0.1, 0.1, 0.1}}).ok());
}

TEST(ScenarioBuffer, NoShippedScenarioIsRefused) {
  for (const std::string& name : samples::kShippedScenarios) {
    SCOPED_TRACE(name);
    const Scenario s = samples::shipped(name);  // throws if the reader refused it
    EXPECT_EQ(validateArmModel(s.problem.model), "");
  }
}

}  // namespace
}  // namespace redlab
