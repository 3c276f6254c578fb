// Pose drags in live mode: while a link is in hand the live step
// holds its joint, so only the drag moves it and the other joints go on tracking the target;
// the drag stops at the joint's limits.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "redlab/kinematics/kinematics.h"
#include "sample_arms.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::tipDistance;

TEST(SessionPoseDrag, AHeldJointMovesOnlyByTheDragWhileTheOthersTrack) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Obstacles, false}).ok());
  session.setRunning(true);
  const Eigen::Vector2d target(0.7, 0.6);
  ASSERT_TRUE(session.apply(edit::MoveTarget{target}).ok());
  // The press: link 2 in hand.
  ASSERT_TRUE(session.holdJoint(1).empty());
  EXPECT_EQ(session.heldJoint(), 1);
  const double held = session.posture()[1];
  // The loop runs between the drag's mouse moves; the joint does not move under the cursor.
  for (int move = 1; move <= 4; ++move) {
    runFrames(session, 15);
    EXPECT_EQ(session.posture()[1], held + 0.05 * (move - 1)) << "move " << move;
    ASSERT_TRUE(session.apply(edit::SetJointValue{1, held + 0.05 * move}).ok());
    EXPECT_EQ(session.livePosture()[1], held + 0.05 * move);
  }
  // Held still, the slider and the elbow still bring the tip to the target.
  runFrames(session, 240);
  EXPECT_EQ(session.posture()[1], held + 0.2);
  EXPECT_LT(tipDistance(session, target), 1e-3);
  EXPECT_EQ(session.lastStep().jointRates[1], 0.0);
  // The release: the loop moves the joint again.
  session.releaseJoint();
  EXPECT_EQ(session.heldJoint(), -1);
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.5, 0.8)}).ok());
  runFrames(session, 30);
  EXPECT_NE(session.posture()[1], held + 0.2);
}

TEST(SessionPoseDrag, TheGhostsHoldTheJointToo) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::AddVariant{"dls"}).ok());
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.7, 0.6)}).ok());
  ASSERT_TRUE(session.holdJoint(2).empty());
  ASSERT_TRUE(session.apply(edit::SetJointValue{2, 0.9}).ok());
  runFrames(session, 60);
  ASSERT_EQ(session.ghosts().size(), 1u);
  EXPECT_EQ(session.ghosts().front().posture[2], 0.9);
  EXPECT_EQ(session.posture()[2], 0.9);
}

TEST(SessionPoseDrag, APoseDragStopsAtTheJointsLimits) {
  // A pose drag once left q2 = 2.28 rad past its pi/2 limit.
  LabSession session;
  const EditOutcome outcome = session.apply(edit::SetJointValue{1, 2.28});
  ASSERT_TRUE(outcome.ok()) << outcome.error;
  EXPECT_EQ(outcome.undoText, "Set posture");
  EXPECT_DOUBLE_EQ(session.posture()[1], kPi / 2);
  ASSERT_TRUE(session.apply(edit::SetJointValue{0, -1.0}).ok());
  EXPECT_DOUBLE_EQ(session.posture()[0], -0.3) << "the slider stops at q_min";
  ASSERT_TRUE(session.apply(edit::SetJointValue{2, 1.0}).ok());
  EXPECT_EQ(session.posture()[2], 1.0) << "inside the range the value is taken as it is";
  EXPECT_EQ(jointsOutsideLimits(session.model(), session.posture()), 0);
  // A joint without limits takes any value.
  ASSERT_TRUE(session.apply(edit::SetJointLimits{2, std::nullopt}).ok());
  ASSERT_TRUE(session.apply(edit::SetJointValue{2, 4.0}).ok());
  EXPECT_EQ(session.posture()[2], 4.0);
}

TEST(SessionPoseDrag, BadJointsAreRefusedAndANewSceneLetsGo) {
  LabSession session;
  const Eigen::VectorXd before = session.posture();
  EXPECT_FALSE(session.apply(edit::SetJointValue{3, 0.1}).ok());
  EXPECT_FALSE(session.apply(edit::SetJointValue{-1, 0.1}).ok());
  EXPECT_FALSE(
      session.apply(edit::SetJointValue{1, std::numeric_limits<double>::quiet_NaN()}).ok());
  EXPECT_EQ(session.posture(), before);
  EXPECT_FALSE(session.holdJoint(3).empty());
  EXPECT_EQ(session.heldJoint(), -1);
  ASSERT_TRUE(session.holdJoint(0).empty());
  ASSERT_TRUE(session.apply(edit::LoadScene{testing::shippedScenario("example-2.9")}).ok());
  EXPECT_EQ(session.heldJoint(), -1);
}

}  // namespace
}  // namespace redlab
