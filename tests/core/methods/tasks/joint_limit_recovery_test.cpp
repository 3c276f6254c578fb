// The joint-limit task's recovery term: the book's task
// (Eq. 2.74-2.77) only stops a joint from moving further toward its limit, so a joint that is
// already past one stays there. With k_q > 0 a joint beyond a limit asks for
// z-dot^d = -k_q (q - q_limit); inside the range nothing changes, so every book number stays.
#include <gtest/gtest.h>

#include <limits>
#include <stdexcept>

#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/joint_limit_task.h"
#include "redlab/scenario/scenario.h"

namespace redlab {
namespace {

ArmModel limitedPrr() {
  ArmModel arm = prrArm();
  arm.joints[0].limits = JointLimits{-0.3, 0.8, 0.05};
  arm.joints[1].limits = JointLimits{-std::numeric_limits<double>::infinity(), 0.1, 0.02};
  return arm;  // joint 3 has no limits
}

TEST(JointLimitRecovery, DesiredRateDrivesAJointPastItsLimitBack) {
  const ArmModel arm = limitedPrr();
  const Eigen::VectorXd q = Eigen::Vector3d(-0.5, 0.4, 3.0);  // q1 below, q2 above its limit
  TaskBlock block;
  JointLimitTask(50.0, 2.0).evaluate(arm, q, {}, block);
  EXPECT_DOUBLE_EQ(block.desiredRate[0], -2.0 * (-0.5 - -0.3));  // +0.4 m/s, back up
  EXPECT_DOUBLE_EQ(block.desiredRate[1], -2.0 * (0.4 - 0.1));    // -0.6 rad/s, back down
  EXPECT_EQ(block.desiredRate[2], 0.0) << "no limits, no recovery";
  EXPECT_EQ(block.weights[0], 50.0) << "W_0 beyond a limit (Eq. 2.74)";
  EXPECT_EQ(block.weights[1], 50.0);
  EXPECT_EQ(block.weights[2], 0.0);
}

TEST(JointLimitRecovery, InsideTheRangeAndWithoutAGainItIsTheBooksTask) {
  const ArmModel arm = limitedPrr();
  TaskBlock block;
  // In a buffer (weight > 0) but inside the range: z-dot^d = 0 (Eq. 2.77).
  JointLimitTask(50.0, 2.0).evaluate(arm, Eigen::Vector3d(0.78, 0.09, 0.0), {}, block);
  EXPECT_GT(block.weights[0], 0.0);
  EXPECT_EQ(block.desiredRate, Eigen::Vector3d::Zero());
  // Past a limit with k_q = 0: the book's task only stops the joint.
  JointLimitTask(50.0).evaluate(arm, Eigen::Vector3d(-0.5, 0.4, 0.0), {}, block);
  EXPECT_EQ(block.desiredRate, Eigen::Vector3d::Zero());
  EXPECT_THROW(JointLimitTask(50.0, -1.0), std::invalid_argument);
  EXPECT_THROW(JointLimitTask(50.0, std::numeric_limits<double>::quiet_NaN()),
               std::invalid_argument);
}

// Example 2.7 started with q2 = 0.4 rad, above its upper limit of 0.1 rad.
Scenario example27StartedPastTheLimit(double recoveryGain) {
  Scenario scenario = loadScenarioFile(findScenario("example-2.7"));
  scenario.plan.initialPosture[1] = 0.4;
  for (ScenarioTask& task : scenario.tasks)
    if (task.type == ScenarioTask::Type::JointLimits)
      task.recoveryGain = recoveryGain;
  rebuildScenarioProblem(scenario);
  return scenario;
}

TEST(JointLimitRecovery, ARunFromOutsideTheRangeEndsInsideWithAGainOfTwo) {
  const double upper = 0.1;
  const TrajectoryResult book = runTrajectory(example27StartedPastTheLimit(0.0));
  ASSERT_FALSE(book.failed) << book.message;
  EXPECT_GT(book.finalPosture()[1], upper) << "the book's task leaves q2 outside";
  const TrajectoryResult recovered = runTrajectory(example27StartedPastTheLimit(2.0));
  ASSERT_FALSE(recovered.failed) << recovered.message;
  EXPECT_LE(recovered.finalPosture()[1], upper);
  EXPECT_TRUE(recovered.reachedTarget) << recovered.message;
}

TEST(JointLimitRecovery, TheGainIsAScenarioFieldThatRoundTrips) {
  const Scenario scenario = example27StartedPastTheLimit(2.0);
  const std::string text = toJson(scenario);
  EXPECT_NE(text.find("\"recovery_gain\": 2"), std::string::npos) << text;
  const Scenario reread = parseScenario(text, "<saved>");
  EXPECT_TRUE(sameScenario(reread, scenario));
  // The shipped example keeps the book's task: no recovery_gain written.
  EXPECT_EQ(toJson(loadScenarioFile(findScenario("example-2.7"))).find("recovery_gain"),
            std::string::npos);
  EXPECT_THROW(parseScenario(R"({"version": 1, "name": "x", "arm": "PRR",
      "initial_posture": [0, 0, 0], "target": [1.2, 0.2],
      "method": {"name": "config"},
      "tasks": [{"type": "joint_limits", "recovery_gain": -1}]})",
                             "<bad>"),
               ScenarioError);
}

}  // namespace
}  // namespace redlab
