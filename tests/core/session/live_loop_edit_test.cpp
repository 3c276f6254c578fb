// The live loop's K and speed limit as part of the scene: one named edit that undo brings
// back, what the live step then does with them, and what a loaded scene's live section sets.
#include <gtest/gtest.h>

#include "session_helpers.h"

namespace redlab {
namespace live_loop_edit_test {

using testing::shippedScenario;

// A session in live mode on Example 2.6, whose target is far enough that K (x^d - x) is the
// speed limit's business only for a large K.
class LiveLoopEditTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(session_.apply(edit::LoadScene{shippedScenario("example-2.6")}).ok());
    ASSERT_TRUE(session_.setMode(RunMode::Live).empty());
  }
  LabSession session_;
};

TEST_F(LiveLoopEditTest, TheEditNamesItselfAndChangesTheSceneAndTheLoop) {
  const EditOutcome outcome = session_.apply(edit::SetLiveLoop{ScenarioLive{1.5, 0.25}});
  ASSERT_TRUE(outcome.ok()) << outcome.error;
  EXPECT_EQ(outcome.undoText, "Change live loop");
  EXPECT_EQ(session_.scenario().live.gain, 1.5);
  EXPECT_EQ(session_.scenario().live.maxSpeed, 0.25);
  EXPECT_EQ(session_.liveOptions().gain, 1.5);
  EXPECT_EQ(session_.liveOptions().maxSpeed, 0.25);
  // The scene Save writes carries them.
  EXPECT_EQ(session_.currentScenario().live.gain, 1.5);
  EXPECT_EQ(session_.currentScenario().live.maxSpeed, 0.25);
}

TEST_F(LiveLoopEditTest, TheLiveStepFollowsTheScenesGainAndSpeedLimit) {
  // A small K keeps K |x^d - x| under the speed limit: the commanded x-dot is K times the error.
  for (const double gain : {0.1, 0.2}) {
    ASSERT_TRUE(session_.apply(edit::SetLiveLoop{ScenarioLive{gain, 5.0}}).ok());
    session_.step();
    const LiveStepResult& step = session_.lastStep();
    ASSERT_TRUE(step.ok()) << step.message;
    ASSERT_GT(step.error.head<2>().norm(), 0.1);
    EXPECT_TRUE(step.plannedVelocity.head<2>().isApprox(gain * step.error.head<2>(), 1e-12))
        << "K = " << gain;
  }
  // A large K meets the speed limit, which then sets |x-dot|.
  ASSERT_TRUE(session_.apply(edit::SetLiveLoop{ScenarioLive{50.0, 0.05}}).ok());
  session_.step();
  EXPECT_NEAR(session_.lastStep().plannedVelocity.head<2>().norm(), 0.05, 1e-12);
}

TEST_F(LiveLoopEditTest, RefusedValuesNameTheFieldAndChangeNothing) {
  const SceneSnapshot before = session_.snapshot();
  const LiveStepOptions options = session_.liveOptions();
  const EditOutcome zeroGain = session_.apply(edit::SetLiveLoop{ScenarioLive{0.0, 0.6}});
  EXPECT_FALSE(zeroGain.ok());
  EXPECT_NE(zeroGain.error.find("gain"), std::string::npos) << zeroGain.error;
  const EditOutcome badSpeed = session_.apply(edit::SetLiveLoop{ScenarioLive{4.0, -1.0}});
  EXPECT_FALSE(badSpeed.ok());
  EXPECT_NE(badSpeed.error.find("maxSpeed"), std::string::npos) << badSpeed.error;
  EXPECT_TRUE(sameSnapshot(session_.snapshot(), before));
  EXPECT_EQ(session_.liveOptions().gain, options.gain);
  EXPECT_EQ(session_.liveOptions().maxSpeed, options.maxSpeed);
}

TEST_F(LiveLoopEditTest, RestoringASnapshotBringsTheLoopBack) {
  const SceneSnapshot before = session_.snapshot();
  const double gain = session_.liveOptions().gain;
  ASSERT_TRUE(session_.apply(edit::SetLiveLoop{ScenarioLive{gain * 3.0, 0.3}}).ok());
  const SceneSnapshot after = session_.snapshot();
  EXPECT_FALSE(sameSnapshot(before, after));
  ASSERT_TRUE(session_.restore(before).empty());
  EXPECT_EQ(session_.liveOptions().gain, gain);
  ASSERT_TRUE(session_.restore(after).empty());
  EXPECT_EQ(session_.liveOptions().gain, gain * 3.0);
  EXPECT_EQ(session_.liveOptions().maxSpeed, 0.3);
}

TEST_F(LiveLoopEditTest, AShownRunStaysThroughALiveLoopEdit) {
  ASSERT_TRUE(session_.planTrajectory().empty());
  ASSERT_TRUE(session_.trajectory().has_value());
  session_.setCursor(40);
  ASSERT_TRUE(session_.apply(edit::SetLiveLoop{ScenarioLive{2.0, 0.4}}).ok());
  EXPECT_TRUE(session_.trajectory().has_value());
  EXPECT_EQ(session_.mode(), RunMode::Trajectory);
  EXPECT_EQ(session_.cursor(), 40);
}

TEST_F(LiveLoopEditTest, ALoadedSceneBringsItsLiveSectionAndTheFrameKeepsItsDt) {
  LiveStepOptions app = session_.liveOptions();
  app.timeStep = 1.0 / 30.0;
  ASSERT_TRUE(session_.setLiveOptions(app).empty());
  Scenario tuned = shippedScenario("example-2.9");
  tuned.live = ScenarioLive{6.0, 0.2};
  ASSERT_TRUE(session_.apply(edit::LoadScene{tuned}).ok());
  EXPECT_EQ(session_.liveOptions().gain, 6.0);
  EXPECT_EQ(session_.liveOptions().maxSpeed, 0.2);
  EXPECT_EQ(session_.liveOptions().timeStep, 1.0 / 30.0);
  // setLiveOptions() is the app's dt and limits; K and the speed stay the scene's.
  app.gain = 99.0;
  ASSERT_TRUE(session_.setLiveOptions(app).empty());
  EXPECT_EQ(session_.liveOptions().gain, 6.0);
  app.gain = -1.0;
  EXPECT_FALSE(session_.setLiveOptions(app).empty()) << "still checked";
}

}  // namespace live_loop_edit_test
}  // namespace redlab
