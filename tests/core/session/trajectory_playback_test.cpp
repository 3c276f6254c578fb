// The session's trajectory mode: planning Sec. 2.3 from the live posture, the book's answer at
// the last sample, real-time playback, seeking, and re-running after an edit.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/methods/tasks/joint_limit_task.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::shippedScenario;

TEST(SessionTrajectory, Example29EndsAtTheCoreAndTheBookPosture) {
  LabSession session;
  const Scenario scenario = shippedScenario("example-2.9");
  ASSERT_TRUE(session.apply(edit::LoadScene{scenario}).ok());
  ASSERT_TRUE(session.planTrajectory().empty()) << session.status();
  ASSERT_EQ(session.mode(), RunMode::Trajectory);
  ASSERT_TRUE(session.trajectory().has_value());
  const TrajectoryResult core = runTrajectory(scenario);
  ASSERT_EQ(session.trajectory()->size(), core.size());
  session.setCursor(session.trajectory()->size() - 1);
  EXPECT_LT((session.posture() - core.finalPosture()).cwiseAbs().maxCoeff(), 1e-12);
  // The book's printed answer (Eq. 2.122).
  EXPECT_NEAR(session.posture()[0], 0.1841, 5e-5);
  EXPECT_NEAR(session.posture()[1], 0.3668, 5e-5);
  EXPECT_NEAR(session.posture()[2], -0.4254, 5e-5);
  EXPECT_FALSE(session.statusIsError()) << session.status();
  EXPECT_NE(testing::said(session, RunMessageId::ReachedTarget), nullptr);
}

TEST(SessionTrajectory, PlaybackAdvancesInRealTimeAndStopsAtTheEnd) {
  LabSession session;
  ASSERT_TRUE(session.planTrajectory().empty());
  const double dt = session.scenario().plan.period / session.scenario().plan.intervals;
  session.setRunning(true);
  runFrames(session, 60);  // one second at 60 Hz
  EXPECT_NEAR(session.trajectory()->history.time(session.cursor()), 1.0, dt + 1e-9);
  session.stepCursor(-1000000);
  EXPECT_EQ(session.cursor(), 0);
  session.stepCursor(1);
  EXPECT_EQ(session.cursor(), 1);
  EXPECT_EQ(session.posture(), session.trajectory()->history.q().col(1));
  // Past the end the cursor stays on the last sample and the clock stops.
  session.step(1e3);
  EXPECT_EQ(session.cursor(), session.trajectory()->size() - 1);
  EXPECT_FALSE(session.running());
  // Starting again from the end starts from the beginning.
  session.setRunning(true);
  EXPECT_EQ(session.cursor(), 0);
}

TEST(SessionTrajectory, EditingTheSceneReRunsTheShownTrajectoryKeepingTheCursor) {
  LabSession session;
  ASSERT_TRUE(session.planTrajectory().empty());
  session.setCursor(400);
  session.takeChanges();
  const Eigen::Vector2d moved(0.7, 0.65);
  ASSERT_TRUE(session.apply(edit::MoveTarget{moved}).ok());
  EXPECT_TRUE(session.takeChanges() & kTrajectoryChanged);
  EXPECT_EQ(session.cursor(), 400);
  EXPECT_FALSE(session.statusIsError()) << session.status();
  const Eigen::VectorXd last = session.trajectory()->finalPosture();
  EXPECT_LT((forwardKinematics(session.model(), last, TaskSpace::Position) - moved).norm(), 1e-3);
  EXPECT_EQ(session.plannedTarget(), moved);
}

TEST(SessionTrajectory, APlanChangeIsKeptForTheNextRunAndANewPostureGoesBackToLive) {
  LabSession session;
  ASSERT_TRUE(session.planTrajectory().empty());
  ASSERT_TRUE(session.apply(edit::SetPlan{5.0, 200, 2.0, Integrator::RungeKutta4}).ok());
  EXPECT_EQ(session.trajectory()->size(), 1001) << "a plan change does not re-run by itself";
  ASSERT_TRUE(session.planTrajectory().empty());
  EXPECT_EQ(session.trajectory()->size(), 201);
  EXPECT_DOUBLE_EQ(session.trajectory()->history.time(200), 5.0);
  const RunMessage* plan = testing::said(session, RunMessageId::LinePlan);
  ASSERT_NE(plan, nullptr);
  ASSERT_EQ(plan->count(0), 200);
  ASSERT_TRUE(session.apply(edit::SetPosture{Eigen::Vector3d(0.1, 0.2, 0.3)}).ok());
  EXPECT_EQ(session.mode(), RunMode::Live);
  EXPECT_FALSE(session.trajectory().has_value());
  // The summary of a dropped run does not stay in the status line.
  EXPECT_TRUE(session.runSummary().empty());
  EXPECT_EQ(session.status().find("Trajectory of"), std::string::npos) << session.status();
}

TEST(SessionTrajectory, Example27AtTheEndNamesTheActiveTaskWhoseWeightTheMatricesShow) {
  // Once, at t = 10 s, the status said "active: none" (the run's history
  // resolves nothing at its last instant) while the matrix inspector, evaluating the tasks at
  // the posture, showed W_c = 19.9 for q2. Both now read shownRates().
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.7")}).ok());
  ASSERT_TRUE(session.planTrajectory().empty()) << session.status();
  const TrajectoryResult& run = *session.trajectory();
  // Inside the run the instant on screen is the run's own step.
  session.setCursor(500);
  EXPECT_EQ(activeTaskNames(session.shownRates()), run.history.activeTaskNames(500));
  EXPECT_LT((session.shownRates().resolution.jointRates - run.history.jointRates().col(500)).norm(),
            1e-12);
  // At t = T.
  session.setCursor(run.size() - 1);
  const RateStep& shown = session.shownRates();
  const std::vector<LabelledMatrix> matrices =
      methodMatrices(session.settings(), shown.resolution, shown.jacobian, shown.extra);
  const LabelledMatrix* wc = matrixByKey(matrices, "W_c");
  ASSERT_NE(wc, nullptr);
  ASSERT_EQ(wc->value.size(), 3);
  const double expected =
      jointLimitWeight(session.posture()[1], *session.model().joints[1].limits, 50.0);
  EXPECT_NEAR(expected, 19.9, 0.05) << "the book's q2 = 0.0887 rad, 0.0113 rad into the buffer";
  EXPECT_DOUBLE_EQ(wc->value(1), expected);
  EXPECT_EQ(activeTaskNames(shown), std::vector<std::string>{"joint limits"});
  EXPECT_TRUE(shown.resolution.ok()) << shown.resolution.message;
  EXPECT_EQ(shown.resolution.jointRates.norm(), 0.0) << "nothing planned: x-dot = 0, at rest";
}

TEST(SessionTrajectory, ResetGoesBackToTheFirstSample) {
  LabSession session;
  ASSERT_TRUE(session.planTrajectory().empty());
  session.setCursor(700);
  const EditOutcome outcome = session.reset();
  EXPECT_TRUE(outcome.ok());
  EXPECT_TRUE(outcome.undoText.empty()) << "moving the cursor is not an edit";
  EXPECT_EQ(session.cursor(), 0);
  EXPECT_EQ(session.mode(), RunMode::Trajectory);
}

}  // namespace
}  // namespace redlab
