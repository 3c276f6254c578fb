// The recovery gains of the switchable tasks as session edits: k_q of the joint-limit task
// (z-dot^d = 0 in the book, Eq. 2.77, so 0 in its examples) and k_r of the obstacle task are
// set separately, and the status line of a joint past its limit says where k_q is set.
#include <gtest/gtest.h>

#include <string>

#include "redlab/methods/task_description.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/lab_session.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::shippedScenario;

const TaskParameter& limitRecovery() {
  return taskParameter(TaskType::JointLimits, TaskField::RecoveryGain);
}

// Puts `session` on Example 2.7 in live mode with q2 beyond its upper limit of 0.1 rad.
void example27PastTheLimit(LabSession& session) {
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.7")}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  Eigen::VectorXd q = session.posture();
  q[1] = session.model().joints[1].limits->upper + 0.05;
  ASSERT_TRUE(session.apply(edit::SetPosture{q}).ok());
}

TEST(SessionRecoveryGain, TheBooksJointLimitTaskHasNoRecoveryAndTheStatusSaysWhereToSetIt) {
  LabSession session;
  example27PastTheLimit(session);
  EXPECT_EQ(session.recoveryGain(SessionTask::JointLimits), 0.0) << "z-dot^d = 0, Eq. 2.77";
  session.step();
  const std::string& status = session.status();
  EXPECT_NE(status.find("q2 is past its upper limit"), std::string::npos) << status;
  EXPECT_NE(status.find("only stops it going further"), std::string::npos) << status;
  EXPECT_NE(status.find(std::string("set ") + limitRecovery().rowLabel + " in the Solver panel"),
            std::string::npos)
      << status;
  // With k_q = 0 the joint stays outside its range.
  const double before = session.posture()[1];
  runFrames(session, 60);
  EXPECT_GE(session.posture()[1], before - 1e-9);
}

TEST(SessionRecoveryGain, AJointLimitGainBringsTheJointBackAndLeavesThePushOutAlone) {
  LabSession session;
  example27PastTheLimit(session);
  const double pushOut = session.recoveryGain(SessionTask::Obstacles);
  ASSERT_TRUE(session.apply(edit::SetRecoveryGain{SessionTask::JointLimits, 2.0}).ok());
  EXPECT_EQ(session.recoveryGain(SessionTask::JointLimits), 2.0);
  EXPECT_EQ(session.recoveryGain(SessionTask::Obstacles), pushOut);
  session.step();
  EXPECT_NE(session.status().find("brings it back"), std::string::npos) << session.status();
  runFrames(session, 180);  // 3 s at k_q = 2/s: e^-6 of the excess is left
  EXPECT_LE(session.posture()[1], session.model().joints[1].limits->upper + 1e-3);
  // The gain is the scenario's: a saved and re-read scene has it.
  const Scenario reread = parseScenario(toJson(session.currentScenario()), "<saved>");
  LabSession other;
  ASSERT_TRUE(other.apply(edit::LoadScene{reread}).ok());
  EXPECT_EQ(other.recoveryGain(SessionTask::JointLimits), 2.0);
}

TEST(SessionRecoveryGain, ABadGainIsRefusedNamingTheField) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.7")}).ok());
  const SceneSnapshot before = session.snapshot();
  const EditOutcome negative = session.apply(edit::SetRecoveryGain{SessionTask::JointLimits, -1.0});
  EXPECT_FALSE(negative.ok());
  EXPECT_NE(negative.error.find(limitRecovery().rowLabel), std::string::npos) << negative.error;
  const EditOutcome orientation =
      session.apply(edit::SetRecoveryGain{SessionTask::Orientation, 1.0});
  EXPECT_FALSE(orientation.ok());
  EXPECT_NE(orientation.error.find("recovery gain"), std::string::npos) << orientation.error;
  EXPECT_TRUE(sameSnapshot(session.snapshot(), before));
}

}  // namespace
}  // namespace redlab
