// The session's live mode: one live step per frame toward the target, the trace the plots
// read, the Box2D check of every frame and a failing method that keeps the posture.
#include <gtest/gtest.h>

#include <limits>

#include "redlab/kinematics/kinematics.h"
#include "redlab/session/lab_defaults.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::tipDistance;

TEST(SessionLive, OpensOnAReadyLiveScene) {
  LabSession session;
  EXPECT_EQ(session.mode(), RunMode::Live);
  EXPECT_FALSE(session.running());
  EXPECT_EQ(session.model().dof(), 3);
  EXPECT_EQ(session.obstacles().size(), 1u);
  EXPECT_TRUE(session.taskEnabled(SessionTask::JointLimits));
  EXPECT_TRUE(session.taskEnabled(SessionTask::Obstacles));
  EXPECT_FALSE(session.status().empty()) << "a hint for the first-time user";
  EXPECT_FALSE(session.statusIsError());
  // At rest on its target.
  EXPECT_LT(tipDistance(session, session.target().head<2>()), 1e-12);
}

TEST(SessionLive, StepsFollowTheTargetAndFillTheTrace) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Obstacles, false}).ok());
  const Eigen::Vector2d target(0.7, 0.6);
  ASSERT_TRUE(session.apply(edit::MoveTarget{target}).ok());
  session.takeChanges();
  runFrames(session, 240);
  EXPECT_TRUE(session.takeChanges() & kFrameChanged);
  EXPECT_LT(tipDistance(session, target), 1e-3);
  EXPECT_NEAR(session.liveTime(), 240 * session.liveOptions().timeStep, 1e-9);
  ASSERT_EQ(session.trace().size(), 240u) << "four seconds fit the ten-second window";
  EXPECT_NEAR(session.trace().back().time, session.liveTime(), 1e-12);
  EXPECT_EQ(session.trace().back().q, session.posture());
  // The sample's velocity is the achieved J_e q-dot and its error the distance left before
  // the step.
  const TraceSample& last = session.trace().back();
  const Eigen::MatrixXd jacobian =
      endEffectorJacobian(session.model(), session.trace()[238].q, TaskSpace::Position);
  EXPECT_LT((last.velocity - session.lastStep().rates.jacobian * last.jointRates).norm(), 1e-12);
  EXPECT_EQ(jacobian.cols(), 3);
}

TEST(SessionLive, TraceKeepsTenSecondsOldestFirst) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.8, 0.5)}).ok());
  runFrames(session, 900);  // 15 s at 60 Hz
  const LiveTrace& trace = session.trace();
  ASSERT_FALSE(trace.empty());
  EXPECT_LE(trace.back().time - trace.front().time, kTraceSeconds + 1e-9);
  EXPECT_GE(trace.back().time - trace.front().time, kTraceSeconds - 2 * 1.0 / 60.0);
  double previous = -1.0;
  for (const TraceSample& sample : trace) {
    EXPECT_GT(sample.time, previous);
    previous = sample.time;
  }
}

TEST(SessionLive, ObstacleOnALinkIsReportedAndAvoidancePushesTheLinkOut) {
  LabSession session;
  runFrames(session, 120);
  const Eigen::Matrix2Xd points = framePoints(session.model(), session.posture());
  const Eigen::Vector2d middle = 0.5 * (points.col(1) + points.col(2));
  ASSERT_TRUE(session.apply(edit::MoveObstacle{0, middle}).ok());
  EXPECT_TRUE(session.collisions().anyOverlap) << "the paused scene is checked at once";
  runFrames(session, 240);
  EXPECT_FALSE(session.collisions().anyOverlap)
      << "clearance " << session.collisions().minClearance;
}

TEST(SessionLive, WithoutAvoidanceTheLinkStaysInTheObstacle) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Obstacles, false}).ok());
  const Eigen::Matrix2Xd points = framePoints(session.model(), session.posture());
  ASSERT_TRUE(session.apply(edit::MoveObstacle{0, 0.5 * (points.col(1) + points.col(2))}).ok());
  runFrames(session, 120);
  EXPECT_TRUE(session.collisions().anyOverlap);
}

TEST(SessionLive, FailingMethodKeepsThePostureAndSaysWhy) {
  LabSession session;
  // The augmented method needs exactly n - m = 1 task row; two tasks give 3 + 3 rows.
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::Augmented}).ok());
  const Eigen::VectorXd before = session.posture();
  session.step();
  EXPECT_TRUE(session.statusIsError());
  EXPECT_NE(session.status().find("posture is kept"), std::string::npos) << session.status();
  // The refusal says how to fix it.
  EXPECT_NE(session.status().find("tick Hold orientation"), std::string::npos) << session.status();
  // Done as it says, the method runs.
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Obstacles, false}).ok());
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::JointLimits, false}).ok());
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Orientation, true}).ok());
  session.step();
  EXPECT_TRUE(session.lastStep().ok()) << session.lastStep().message;
  EXPECT_EQ(session.posture(), before);
  // A method that works again clears the message at the next good frame.
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::DampedLeastSquares}).ok());
  session.step();
  EXPECT_FALSE(session.statusIsError()) << session.status();
}

TEST(SessionLive, ClockRunsOnlyWhenStartedAndStepTakesItsDt) {
  LabSession session;
  session.setRunning(true);
  EXPECT_TRUE(session.running());
  EXPECT_TRUE(session.takeChanges() & kRunningChanged);
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.9, 0.4)}).ok());
  session.step(0.05);
  EXPECT_NEAR(session.liveTime(), 0.05, 1e-15);
  session.setRunning(false);
  EXPECT_FALSE(session.running());
  // Frames of no time, negative or not-a-number time change nothing.
  const Eigen::VectorXd posture = session.posture();
  session.step(0.0);
  session.step(-0.1);
  session.step(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(session.posture(), posture);
  EXPECT_NEAR(session.liveTime(), 0.05, 1e-15);
}

TEST(SessionLive, AJointDraggedPastItsLimitIsSaidAndBroughtBack) {
  // A pose drag once left q2 = 2.28 rad past its pi/2 limit
  // and the tip stalled 416 mm from an easy target. The app's scene recovers it (k_q = 2/s).
  LabSession session;
  const Eigen::Vector2d target = session.target().head<2>();
  Eigen::VectorXd q = session.posture();
  q[1] = 2.28;
  ASSERT_TRUE(session.apply(edit::SetPosture{q}).ok());
  session.step();
  EXPECT_TRUE(session.statusIsError());
  EXPECT_NE(session.status().find("q2 is past its upper limit"), std::string::npos)
      << session.status();
  EXPECT_NE(session.status().find("brings it back"), std::string::npos) << session.status();
  runFrames(session, 180);  // 3 s
  const JointLimits& limits = *session.model().joints[1].limits;
  EXPECT_LE(session.posture()[1], limits.upper) << "back inside its range";
  // With q1 and q2 both in their buffers the arm then creeps along the limits (the slow
  // approach a lecturer once took for a trap) and reaches the target within 25 s.
  runFrames(session, 1320);
  EXPECT_LT(tipDistance(session, target), 1e-3);
  EXPECT_EQ(jointsOutsideLimits(session.model(), session.posture()), 0);
  EXPECT_FALSE(session.statusIsError()) << session.status();
}

TEST(SessionLive, AMethodThatIgnoresTheLimitsSaysNothingBringsTheJointBack) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::DampedLeastSquares}).ok());
  Eigen::VectorXd q = session.posture();
  q[0] = 0.9;  // past q1's upper limit of 0.8 m
  ASSERT_TRUE(session.apply(edit::SetPosture{q}).ok());
  session.step();
  EXPECT_NE(session.status().find("q1 is past its upper limit 0.8 m"), std::string::npos)
      << session.status();
  EXPECT_NE(session.status().find("dls ignores"), std::string::npos) << session.status();
}

}  // namespace
}  // namespace redlab
