// Planning as a job that leaves the session: preparePlan() copies what the
// run needs, runPlanJob() runs it without the session, acceptPlan() installs it only if the
// scene is still the one it was planned for. A plan runner receives the long jobs.
#include <gtest/gtest.h>

#include <atomic>
#include <string>
#include <vector>

#include "session_helpers.h"

namespace redlab {
namespace {

using testing::shippedScenario;

void expectSameRun(const TrajectoryResult& actual, const TrajectoryResult& expected) {
  ASSERT_EQ(actual.size(), expected.size());
  EXPECT_EQ(actual.history.q(), expected.history.q());
  EXPECT_EQ(actual.history.x(), expected.history.x());
  EXPECT_EQ(actual.reachedTarget, expected.reachedTarget);
  EXPECT_EQ(actual.residual, expected.residual);
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

class PlanJobTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(session_.apply(edit::LoadScene{shippedScenario("example-2.9")}).ok());
    // Opening planned the scene's run; a posture edit takes the arm live and drops it, the
    // state these tests plan from.
    ASSERT_TRUE(session_.apply(edit::SetPosture{session_.startPosture()}).ok());
    ASSERT_FALSE(session_.trajectory().has_value());
  }
  /// Hands every plan, however short, to a runner that only keeps the job.
  void keepJobs() {
    session_.setPlanRunner([this](PlanJob job) { jobs_.push_back(std::move(job)); }, 0);
  }

  LabSession session_;
  std::vector<PlanJob> jobs_;
};

TEST_F(PlanJobTest, AJobPreparedRunAndAcceptedInstallsWhatAPlanInTheCallInstalls) {
  LabSession inTheCall;
  ASSERT_TRUE(inTheCall.apply(edit::LoadScene{shippedScenario("example-2.9")}).ok());
  ASSERT_TRUE(inTheCall.planTrajectory().empty()) << inTheCall.status();

  const PlanJob job = session_.preparePlan(false);
  EXPECT_EQ(job.totalSteps(), job.plan.intervals + 1);
  EXPECT_EQ(job.plan.initialPosture, session_.startPosture());
  EXPECT_EQ(job.plan.target, session_.sceneTarget());
  EXPECT_FALSE(session_.trajectory().has_value()) << "preparing changes nothing";
  ASSERT_TRUE(session_.acceptPlan(runPlanJob(job)).empty()) << session_.status();

  ASSERT_TRUE(session_.trajectory().has_value());
  expectSameRun(*session_.trajectory(), *inTheCall.trajectory());
  EXPECT_EQ(session_.mode(), RunMode::Trajectory);
  EXPECT_EQ(session_.cursor(), 0);
  EXPECT_EQ(session_.status(), inTheCall.status());
  EXPECT_FALSE(session_.runSummary().empty());
  EXPECT_EQ(session_.runSummary(), inTheCall.runSummary());
  EXPECT_EQ(session_.plannedTarget(), inTheCall.plannedTarget());
  EXPECT_FALSE(session_.planning());
}

TEST_F(PlanJobTest, AJobMadeStaleByAnEditIsDroppedAndSaysSo) {
  const PlanJob job = session_.preparePlan(false);
  ASSERT_TRUE(session_.apply(edit::MoveObstacle{0, Eigen::Vector2d(0.3, 0.2)}).ok());
  const std::string answer = session_.acceptPlan(runPlanJob(job));
  EXPECT_TRUE(contains(answer, "dropped")) << answer;
  EXPECT_FALSE(session_.trajectory().has_value());
  EXPECT_EQ(session_.mode(), RunMode::Live);
}

TEST_F(PlanJobTest, ASetCancelFlagStopsTheJobAtOnceAndNothingIsInstalled) {
  const PlanJob job = session_.preparePlan(false);
  const std::atomic<bool> cancel{true};
  std::atomic<long long> stepsDone{0};
  PlanOutcome outcome = runPlanJob(job, &cancel, &stepsDone);
  EXPECT_TRUE(outcome.cancelled);
  EXPECT_EQ(stepsDone.load(), 1) << "the run stops after the step that saw the flag";
  EXPECT_LT(stepsDone.load(), job.totalSteps());
  EXPECT_EQ(outcome.run.size(), 0) << "a cancelled outcome keeps no history";
  EXPECT_FALSE(session_.acceptPlan(std::move(outcome)).empty());
  EXPECT_FALSE(session_.trajectory().has_value());
  EXPECT_EQ(session_.status(), "Planning cancelled");
  EXPECT_FALSE(session_.statusIsError());
}

TEST_F(PlanJobTest, AnUncancelledJobCountsEveryStepOfEveryArm) {
  ASSERT_TRUE(session_.apply(edit::LoadScene{shippedScenario("compare-obstacle-avoidance")}).ok());
  const PlanJob job = session_.preparePlan(false);
  ASSERT_EQ(job.variants.size(), 3u);
  const std::atomic<bool> cancel{false};
  std::atomic<long long> stepsDone{0};
  const PlanOutcome outcome = runPlanJob(job, &cancel, &stepsDone);
  EXPECT_FALSE(outcome.cancelled);
  EXPECT_EQ(stepsDone.load(), job.totalSteps());
  EXPECT_EQ(job.totalSteps(), 3 * (job.plan.intervals + 1));
}

TEST_F(PlanJobTest, ACancelledComparisonRunsNoFurtherVariant) {
  ASSERT_TRUE(session_.apply(edit::LoadScene{shippedScenario("compare-obstacle-avoidance")}).ok());
  const PlanJob job = session_.preparePlan(false);
  const std::atomic<bool> cancel{true};
  std::atomic<long long> stepsDone{0};
  const PlanOutcome outcome = runPlanJob(job, &cancel, &stepsDone);
  EXPECT_TRUE(outcome.cancelled);
  EXPECT_EQ(stepsDone.load(), 1) << "only the first step of the scene's own run";
  EXPECT_TRUE(outcome.rows.empty());
  EXPECT_TRUE(outcome.variantRuns.empty());
}

TEST_F(PlanJobTest, CompareModeThroughAJobMatchesThePlanInTheCall) {
  const Scenario scenario = shippedScenario("compare-obstacle-avoidance");
  LabSession inTheCall;
  ASSERT_TRUE(inTheCall.apply(edit::LoadScene{scenario}).ok());
  ASSERT_TRUE(inTheCall.planTrajectory().empty()) << inTheCall.status();
  ASSERT_TRUE(session_.apply(edit::LoadScene{scenario}).ok());
  keepJobs();

  ASSERT_TRUE(session_.planTrajectory().empty());
  ASSERT_EQ(jobs_.size(), 1u);
  ASSERT_TRUE(session_.acceptPlan(runPlanJob(jobs_.front())).empty()) << session_.status();

  expectSameRun(*session_.trajectory(), *inTheCall.trajectory());
  const std::vector<ComparisonFigures> rows = session_.comparison();
  const std::vector<ComparisonFigures> expected = inTheCall.comparison();
  ASSERT_EQ(rows.size(), expected.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].label);
    EXPECT_EQ(rows[i].label, expected[i].label);
    EXPECT_EQ(rows[i].finalError, expected[i].finalError);
    EXPECT_EQ(rows[i].largestDeviation, expected[i].largestDeviation);
    EXPECT_EQ(rows[i].collidingSteps, expected[i].collidingSteps);
    EXPECT_EQ(rows[i].smallestClearance, expected[i].smallestClearance);
  }
  ASSERT_EQ(session_.ghosts().size(), inTheCall.ghosts().size());
  for (std::size_t i = 0; i < session_.ghosts().size(); ++i) {
    ASSERT_TRUE(session_.ghosts()[i].run.has_value());
    expectSameRun(*session_.ghosts()[i].run, *inTheCall.ghosts()[i].run);
  }
}

TEST_F(PlanJobTest, WithARunnerAPlanIsHandedOutAndTheSessionGoesOn) {
  keepJobs();
  session_.takeChanges();
  ASSERT_TRUE(session_.planTrajectory().empty());
  ASSERT_EQ(jobs_.size(), 1u);
  EXPECT_TRUE(session_.planning());
  EXPECT_EQ(session_.planningSteps(), jobs_.front().totalSteps());
  EXPECT_TRUE(session_.takeChanges() & kPlanningChanged);
  EXPECT_EQ(session_.status(),
            "Planning " + std::to_string(jobs_.front().totalSteps()) + " steps...");
  EXPECT_EQ(session_.mode(), RunMode::Live) << "until the run lands";

  // Live mode goes on meanwhile; the clock moves the live arm, which is no edit.
  const Eigen::VectorXd before = session_.livePosture();
  ASSERT_TRUE(session_.apply(edit::MoveTarget{Eigen::Vector2d(0.8, 0.3)}).ok());
  ASSERT_EQ(jobs_.size(), 2u) << "the edit plans again, for the edited scene";
  testing::runFrames(session_, 5);
  EXPECT_NE(session_.livePosture(), before);
  EXPECT_TRUE(session_.planning());

  EXPECT_FALSE(session_.acceptPlan(runPlanJob(jobs_[0])).empty()) << "the stale run is dropped";
  EXPECT_FALSE(session_.trajectory().has_value());
  EXPECT_TRUE(session_.planning()) << "the edit's job is still awaited";
  ASSERT_TRUE(session_.acceptPlan(runPlanJob(jobs_[1])).empty()) << session_.status();
  EXPECT_FALSE(session_.planning());
  ASSERT_TRUE(session_.trajectory().has_value());
  EXPECT_EQ(session_.mode(), RunMode::Trajectory);
  // The drag was of the live target: the run still goes to the scene's planned x^d.
  EXPECT_EQ(session_.plannedTarget(), session_.sceneTarget());
  EXPECT_EQ(session_.liveTarget().head<2>(), Eigen::Vector2d(0.8, 0.3));
  EXPECT_NE(testing::said(session_, RunMessageId::LinePlan), nullptr);
}

TEST_F(PlanJobTest, ShortPlansStillRunInTheCallWithARunner) {
  session_.setPlanRunner([this](PlanJob job) { jobs_.push_back(std::move(job)); },
                         session_.preparePlan(false).totalSteps() + 1);
  ASSERT_TRUE(session_.planTrajectory().empty()) << session_.status();
  EXPECT_TRUE(jobs_.empty());
  EXPECT_FALSE(session_.planning());
  EXPECT_TRUE(session_.trajectory().has_value());
}

TEST_F(PlanJobTest, CancellingStopsWaitingAndTheLateRunIsDropped) {
  keepJobs();
  ASSERT_TRUE(session_.planTrajectory().empty());
  session_.cancelPlanning();
  EXPECT_FALSE(session_.planning());
  EXPECT_EQ(session_.status(), "Planning cancelled");
  EXPECT_FALSE(session_.acceptPlan(runPlanJob(jobs_.front())).empty());
  EXPECT_FALSE(session_.trajectory().has_value());
  EXPECT_EQ(session_.status(), "Planning cancelled");
}

TEST_F(PlanJobTest, TakingTheArmOrLeavingForAnotherModeDropsThePlanWithoutANewOne) {
  keepJobs();
  ASSERT_TRUE(session_.planTrajectory().empty());
  ASSERT_TRUE(session_.apply(edit::SetJointValue{1, 0.2}).ok());
  EXPECT_FALSE(session_.planning()) << "a pose drag takes the arm live";
  EXPECT_EQ(jobs_.size(), 1u);
  EXPECT_TRUE(session_.status().empty()) << session_.status();

  ASSERT_TRUE(session_.planTrajectory().empty());
  ASSERT_TRUE(session_.setMode(RunMode::Rates).empty());
  EXPECT_FALSE(session_.planning());
  EXPECT_FALSE(session_.acceptPlan(runPlanJob(jobs_.back())).empty());
  EXPECT_EQ(session_.mode(), RunMode::Rates);
}

TEST_F(PlanJobTest, APlanEditWhilePlanningPlansAgainWithTheNewPlan) {
  keepJobs();
  ASSERT_TRUE(session_.planTrajectory().empty());
  const TrajectoryPlan& plan = session_.scenario().plan;
  ASSERT_TRUE(
      session_.apply(edit::SetPlan{plan.period, 200, plan.deceleration, plan.integrator}).ok());
  ASSERT_EQ(jobs_.size(), 2u);
  EXPECT_EQ(jobs_.back().plan.intervals, 200);
  ASSERT_TRUE(session_.acceptPlan(runPlanJob(jobs_.back())).empty());
  EXPECT_EQ(session_.trajectory()->size(), 201);
}

}  // namespace
}  // namespace redlab
