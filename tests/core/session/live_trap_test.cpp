// The live trap: an arm that comes to rest short of its target, held
// by an obstacle or a limit, either gets back or the status line says what holds it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "redlab/kinematics/kinematics.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::tipDistance;

constexpr double kFrame = 1.0 / 60.0;

// Drags the target from `from` to `to` at `speed` (m/s), one small move per 60 Hz frame, as a
// hand on the canvas does.
void dragTarget(LabSession& session, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                double speed) {
  const int frames =
      std::max(1, static_cast<int>(std::ceil((to - from).norm() / (speed * kFrame))));
  for (int k = 1; k <= frames; ++k) {
    ASSERT_TRUE(session.apply(edit::MoveTarget{from + (to - from) * (double(k) / frames)}).ok());
    session.step(kFrame);
  }
}

bool says(const LabSession& session, const std::string& words) {
  return session.status().find(words) != std::string::npos;
}

TEST(SessionLiveTrap, TheCornerDragAndBackEndsOnTheTargetOrSaysWhatHoldsTheArm) {
  // The lecturer's drag on the default scene: the target to the canvas's top-right corner and
  // back to where the arm held it at 0.00 mm. At 0.5 m/s the arm came back 124.5 mm short, the
  // slider in its upper buffer and link 2 wrapped around O1, and stayed there.
  LabSession session;
  session.setRunning(true);
  const Eigen::Vector2d start = session.target().head<2>();
  ASSERT_LT(tipDistance(session, start), 1e-9);
  for (const double speed : {0.3, 0.5, 1.0, 2.0}) {
    SCOPED_TRACE("drag at " + std::to_string(speed) + " m/s");
    ASSERT_TRUE(session.apply(edit::LoadScene{session.scenario()}).ok());
    dragTarget(session, start, Eigen::Vector2d(2.4, 1.1), speed);
    runFrames(session, 60);
    dragTarget(session, Eigen::Vector2d(2.4, 1.1), start, speed);
    // Up to 45 s for the arm to settle: back on the target, or held at rest with the status
    // saying so. Waiting on after either changes nothing the checks below read.
    for (int second = 0; second < 45; ++second) {
      runFrames(session, 60);
      if (tipDistance(session, start) < 1e-3 ||
          (session.statusIsError() && session.lastStep().jointRates.norm() < 1e-2))
        break;
    }
    const double error = tipDistance(session, start);
    if (error < 1e-3) {
      EXPECT_FALSE(session.statusIsError()) << session.status();
      continue;
    }
    // Stuck: the status says so, with what holds the arm.
    EXPECT_TRUE(session.statusIsError());
    EXPECT_TRUE(says(session, "The arm is stuck")) << session.status();
    EXPECT_TRUE(says(session, "link 2 held by O1")) << session.status();
    EXPECT_TRUE(says(session, "q1 at its upper limit")) << session.status();
    EXPECT_LT(session.lastStep().jointRates.norm(), 1e-2) << "at rest";
  }
}

TEST(SessionLiveTrap, AnUnreachableTargetIsSaidToBeOutOfReach) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Obstacles, false}).ok());
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::JointLimits, false}).ok());
  // Straight up, 1.6 m: l2 + l3 = 1 m, whatever the slider does.
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.4, 1.6)}).ok());
  runFrames(session, 600);
  EXPECT_TRUE(session.statusIsError());
  EXPECT_TRUE(says(session, "The arm is stuck")) << session.status();
  EXPECT_TRUE(says(session, "out of its reach")) << session.status();
  // Brought back within reach, the arm moves again and the message goes.
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.6, 0.7)}).ok());
  runFrames(session, 300);
  EXPECT_LT(tipDistance(session, Eigen::Vector2d(0.6, 0.7)), 1e-3);
  EXPECT_FALSE(session.statusIsError()) << session.status();
  EXPECT_FALSE(says(session, "stuck")) << session.status();
}

TEST(SessionLiveTrap, AnArmThatFollowsIsNeverCalledStuck) {
  LabSession session;
  const Eigen::Vector2d start = session.target().head<2>();
  // A slow drag the arm follows, and a rest on the target.
  for (int k = 1; k <= 240; ++k) {
    ASSERT_TRUE(session.apply(edit::MoveTarget{start + Eigen::Vector2d(-0.001 * k, 0.0)}).ok());
    session.step(kFrame);
    ASSERT_FALSE(session.statusIsError()) << "frame " << k << ": " << session.status();
  }
  runFrames(session, 300);
  EXPECT_FALSE(session.statusIsError()) << session.status();
}

TEST(SessionLiveTrap, AJointHeldByAPoseDragIsNamed) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Obstacles, false}).ok());
  ASSERT_TRUE(session.holdJoint(0).empty());
  // With the slider held at 0.25 m, a target 1.2 m to the right is out of reach.
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(1.6, 0.3)}).ok());
  runFrames(session, 300);
  EXPECT_TRUE(says(session, "q1 held by the pose drag")) << session.status();
}

}  // namespace
}  // namespace redlab
