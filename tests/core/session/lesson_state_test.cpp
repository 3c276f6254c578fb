// A lesson step's state shown in the session: mode, method, compare list and the cursor at the
// step's time; the step's own scene comes back after the user left it.
#include <gtest/gtest.h>

#include <cmath>

#include "redlab/session/lab_session.h"
#include "redlab/session/lesson_state.h"
#include "session_helpers.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using testing::shippedScenario;

LessonState trajectoryAt(double time) {
  LessonState state;
  state.mode = LessonMode::Trajectory;
  state.time = time;
  return state;
}

ResolverSettings dlsWith(double lambda) {
  ResolverSettings settings;
  settings.method = Method::DampedLeastSquares;
  settings.lambda = lambda;
  return settings;
}

class LessonStateTest : public ::testing::Test {
 protected:
  void open(const std::string& name) {
    scene_ = shippedScenario(name);
    ASSERT_TRUE(session_.apply(edit::LoadScene{scene_}).ok());
  }
  LabSession session_;
  Scenario scene_;
};

TEST_F(LessonStateTest, ATrajectoryStepPlansTheRunAndPutsTheCursorNearestItsTime) {
  open("example-2.6");
  const double time = 0.3 * scene_.plan.period;
  ASSERT_EQ(applyLessonState(session_, scene_, trajectoryAt(time)), "");
  EXPECT_EQ(session_.mode(), RunMode::Trajectory);
  const auto& run = session_.trajectory();
  ASSERT_TRUE(run.has_value());
  const double dt = scene_.plan.period / scene_.plan.intervals;
  EXPECT_LE(std::abs(run->history.time(session_.cursor()) - time), 0.5 * dt + 1e-12);
  EXPECT_TRUE(showsLessonState(session_, scene_, trajectoryAt(time)));
  EXPECT_FALSE(showsLessonState(session_, scene_, trajectoryAt(0.0)));
}

TEST_F(LessonStateTest, AStepWithoutModeTakesTheModeTheSceneIsTaughtIn) {
  open("example-2.4a");
  ASSERT_TRUE(scene_.velocity.has_value());
  EXPECT_EQ(defaultLessonMode(scene_), LessonMode::Rates);
  ASSERT_EQ(session_.setMode(RunMode::Live), "");
  ASSERT_EQ(applyLessonState(session_, scene_, LessonState{}), "");
  EXPECT_EQ(session_.mode(), RunMode::Rates);

  open("example-2.6");
  EXPECT_EQ(defaultLessonMode(scene_), LessonMode::Trajectory);
  ASSERT_EQ(applyLessonState(session_, scene_, LessonState{}), "");
  EXPECT_EQ(session_.mode(), RunMode::Trajectory);
  EXPECT_EQ(session_.cursor(), 0);
}

TEST_F(LessonStateTest, TheStepsMethodReplacesTheScenesAndTheNextStepBringsTheSceneBack) {
  open("example-2.6");
  LessonState damped = trajectoryAt(1.0);
  damped.method = dlsWith(0.25);
  ASSERT_EQ(applyLessonState(session_, scene_, damped), "");
  EXPECT_EQ(session_.settings().method, Method::DampedLeastSquares);
  EXPECT_DOUBLE_EQ(session_.settings().lambda, 0.25);
  ASSERT_EQ(applyLessonState(session_, scene_, trajectoryAt(1.0)), "");
  EXPECT_EQ(session_.settings().method, scene_.problem.settings.method);
}

TEST_F(LessonStateTest, CompareShowsTheScenesListOnlyWhenTheStepAsksForIt) {
  open("compare-pinv-dls");
  ASSERT_FALSE(scene_.variants.empty());
  LessonState compared = trajectoryAt(0.0);
  compared.compare = true;
  ASSERT_EQ(applyLessonState(session_, scene_, compared), "");
  EXPECT_EQ(session_.ghosts().size(), scene_.variants.size());
  ASSERT_EQ(applyLessonState(session_, scene_, trajectoryAt(0.0)), "");
  EXPECT_TRUE(session_.ghosts().empty());
  EXPECT_TRUE(session_.comparison().size() <= 1u);
  // Hidden, not dropped: the scene saved during the step keeps the file's compare list.
  EXPECT_EQ(session_.scenario().variants.size(), scene_.variants.size());
  EXPECT_EQ(session_.currentScenario().variants.size(), scene_.variants.size());
  // A variant added while they are hidden shows them all again.
  ASSERT_TRUE(session_.apply(edit::AddVariant{"mine"}).ok());
  EXPECT_EQ(session_.ghosts().size(), scene_.variants.size() + 1);
}

TEST_F(LessonStateTest, BackToTheStepRestoresItAfterADragAndANewMethod) {
  open("example-2.6");
  const LessonState state = trajectoryAt(2.0);
  ASSERT_EQ(applyLessonState(session_, scene_, state), "");
  Eigen::VectorXd moved = session_.livePosture();
  moved[0] += 0.2;
  ASSERT_TRUE(session_.apply(edit::SetPosture{moved}).ok());
  ASSERT_TRUE(session_.apply(edit::SetMethod{Method::PseudoInverse}).ok());
  EXPECT_FALSE(showsLessonState(session_, scene_, state));

  ASSERT_EQ(applyLessonState(session_, scene_, state), "");
  EXPECT_TRUE(showsLessonState(session_, scene_, state));
  EXPECT_TRUE(session_.livePosture().isApprox(scene_.plan.initialPosture));
  EXPECT_EQ(session_.settings().method, scene_.problem.settings.method);
}

// A time past T (the scene's T shortened after the lesson was read) shows the run's end.
TEST_F(LessonStateTest, ATimePastTheRunShowsItsEnd) {
  open("example-2.6");
  ASSERT_EQ(applyLessonState(session_, scene_, trajectoryAt(scene_.plan.period + 1.0)), "");
  ASSERT_TRUE(session_.trajectory().has_value());
  EXPECT_EQ(session_.cursor(), session_.trajectory()->size() - 1);
}

// A step shows one moment: a trajectory step stops the clock, whatever was playing before.
TEST_F(LessonStateTest, ATrajectoryStepPausesTheClock) {
  open("example-2.6");
  session_.setRunning(true);
  session_.step(0.5);
  ASSERT_TRUE(session_.running());
  ASSERT_EQ(applyLessonState(session_, scene_, trajectoryAt(3.0)), "");
  EXPECT_FALSE(session_.running());
  const double dt = scene_.plan.period / scene_.plan.intervals;
  EXPECT_NEAR(session_.trajectory()->history.time(session_.cursor()), 3.0, 0.5 * dt + 1e-12);
}

TEST_F(LessonStateTest, AStateThatDoesNotFitTheSceneIsRefusedNamingTheField) {
  open("example-2.6");
  LessonState compared;
  compared.compare = true;
  ASSERT_TRUE(scene_.variants.empty());
  EXPECT_NE(applyLessonState(session_, scene_, compared).find("compare"), std::string::npos);
  LessonState badDamping = trajectoryAt(0.0);
  badDamping.method = dlsWith(-1.0);
  EXPECT_NE(applyLessonState(session_, scene_, badDamping).find("method"), std::string::npos);
}

// Every step of every shipped lesson can be shown, and once shown the session says it shows it
// (so "Back to this step" starts disabled), whatever step came before.
TEST(ShippedLessonStates, EveryStepAppliesAndIsRecognisedAsShown) {
  for (const std::string& name : samples::kShippedScenarios) {
    const Scenario scene = shippedScenario(name);
    if (!scene.lesson)
      continue;
    LabSession session;
    ASSERT_TRUE(session.apply(edit::LoadScene{scene}).ok()) << name;
    for (std::size_t k = 0; k < scene.lesson->steps.size(); ++k) {
      const LessonState& state = scene.lesson->steps[k].state;
      EXPECT_EQ(applyLessonState(session, scene, state), "") << name << " step " << k + 1;
      EXPECT_TRUE(showsLessonState(session, scene, state)) << name << " step " << k + 1;
      EXPECT_EQ(session.mode(), runModeOf(lessonMode(scene, state))) << name << " step " << k + 1;
    }
  }
}

}  // namespace
}  // namespace redlab
