// The scene's start posture: every planned run starts from the scenario's initial_posture at
// t = 0, the live mode is a sandbox that never moves it nor the planned target, the one edit
// that does (StartFromLivePosture), what Save writes, and how a scene opens (its run, paused at
// the start; a rate example in rates mode; a long plan waits for Plan).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "redlab/kinematics/kinematics.h"
#include "redlab/session/arm_editing.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::shippedScenario;

double maxDifference(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  EXPECT_EQ(a.size(), b.size());
  return a.size() == b.size() ? (a - b).cwiseAbs().maxCoeff() : 1e300;
}

Eigen::Vector2d tipOf(const LabSession& session, const Eigen::VectorXd& q) {
  return forwardKinematics(session.model(), q, TaskSpace::Position).head<2>();
}

// Drives the live target around a circle of `radius` about `centre` for `seconds`, one live
// frame at a time, as a mouse drag would.
void dragLiveTarget(LabSession& session, const Eigen::Vector2d& centre, double radius,
                    double seconds) {
  const double dt = session.liveOptions().timeStep;
  const int frames = static_cast<int>(std::lround(seconds / dt));
  for (int k = 0; k < frames; ++k) {
    const double angle = 2.0 * k * dt;
    const Eigen::Vector2d point =
        centre + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
    ASSERT_TRUE(session.apply(edit::MoveTarget{point}).ok()) << session.status();
    session.step();
  }
}

// The run as `redundancy-cli run` makes it (app/cli/run_outcome.cpp): the core's
// runTrajectory() on the file's problem, plan and obstacles, recording only the end.
TrajectoryResult cliRun(const Scenario& scenario) {
  TrajectoryRecording recording;
  recording.keepEveryStep = false;
  return runTrajectory(scenario.problem, scenario.plan, scenario.obstacles, recording);
}

TEST(StartPosture, AfterThreeSecondsOfLiveDraggingTrajectoryPlansFromTheFile) {
  const Scenario file = shippedScenario("example-2.6");
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  // A pose drag drops the run, so that the switch below has to plan a new one.
  ASSERT_TRUE(session.apply(edit::SetJointValue{1, 0.4}).ok());
  ASSERT_FALSE(session.trajectory().has_value());
  dragLiveTarget(session, Eigen::Vector2d(0.9, 0.9), 0.3, 3.0);
  EXPECT_NEAR(session.liveTime(), 3.0, 1e-9);
  EXPECT_GT(maxDifference(session.livePosture(), file.plan.initialPosture), 0.1)
      << "the live arm went somewhere else";
  // The sandbox moved neither the start posture nor the planned x^d.
  EXPECT_EQ(session.startPosture(), file.plan.initialPosture);
  EXPECT_EQ(session.sceneTarget(), file.plan.target);
  EXPECT_NE(session.liveTarget(), file.plan.target);

  ASSERT_TRUE(session.setMode(RunMode::Trajectory).empty()) << session.status();
  ASSERT_TRUE(session.trajectory().has_value());
  const TrajectoryResult& run = *session.trajectory();
  EXPECT_EQ(run.history.time(0), 0.0);
  EXPECT_EQ(Eigen::VectorXd(run.history.q().col(0)), file.plan.initialPosture);
  EXPECT_EQ(session.plannedTarget(), file.plan.target);
  const TrajectoryResult core = runTrajectory(file);
  const TrajectoryResult cli = cliRun(file);
  ASSERT_EQ(run.size(), core.size());
  EXPECT_NEAR(run.history.time(run.size() - 1), 10.0, 1e-12);
  EXPECT_LT(maxDifference(run.finalPosture(), core.finalPosture()), 1e-12);
  EXPECT_LT(maxDifference(run.finalPosture(), cli.finalPosture()), 1e-12);
  // Not a flat run: the tip goes from x_1 to the file's target.
  EXPECT_GT((tipOf(session, run.finalPosture()) - tipOf(session, file.plan.initialPosture)).norm(),
            0.1);
  EXPECT_LT((tipOf(session, run.finalPosture()) - file.plan.target.head<2>()).norm(), 1e-3);
}

TEST(StartPosture, ATargetDragMovesTheTargetOfTheMode) {
  const Scenario file = shippedScenario("example-2.6");
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  const Eigen::Vector2d live(0.5, 1.2);
  ASSERT_TRUE(session.apply(edit::MoveTarget{live}).ok());
  EXPECT_EQ(session.target().head<2>(), live);
  EXPECT_EQ(session.sceneTarget(), file.plan.target);
  // In trajectory mode the drag is of the run's x^d, which the run then goes to.
  ASSERT_TRUE(session.setMode(RunMode::Trajectory).empty());
  EXPECT_EQ(session.target(), file.plan.target);
  const Eigen::Vector2d planned(0.8, 1.0);
  ASSERT_TRUE(session.apply(edit::MoveTarget{planned}).ok());
  EXPECT_EQ(session.sceneTarget().head<2>(), planned);
  EXPECT_EQ(session.liveTarget().head<2>(), live);
  EXPECT_EQ(session.plannedTarget().head<2>(), planned);
  EXPECT_EQ(Eigen::VectorXd(session.trajectory()->history.q().col(0)), file.plan.initialPosture);
}

TEST(StartPosture, SaveWritesTheStartPostureAndThePlannedTargetNotTheLiveOnes) {
  const Scenario file = shippedScenario("example-2.6");
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  dragLiveTarget(session, Eigen::Vector2d(0.9, 0.9), 0.3, 1.0);
  const Scenario saved = session.currentScenario();
  EXPECT_EQ(saved.plan.initialPosture, file.plan.initialPosture);
  EXPECT_EQ(saved.plan.target, file.plan.target);
  EXPECT_TRUE(sameScenario(saved, file)) << "live mode changed nothing a file keeps";
  // What the explicit edit sets is saved.
  ASSERT_TRUE(session.apply(edit::StartFromLivePosture{}).ok());
  EXPECT_EQ(session.currentScenario().plan.initialPosture, session.livePosture());
}

TEST(StartPosture, PlanFromTheCurrentPostureIsOneEditThatPlansFromThere) {
  const Scenario file = shippedScenario("example-2.6");
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  dragLiveTarget(session, Eigen::Vector2d(0.9, 0.9), 0.3, 1.0);
  const SceneSnapshot before = session.snapshot();
  const Eigen::VectorXd live = session.livePosture();
  const EditOutcome outcome = session.apply(edit::StartFromLivePosture{});
  ASSERT_TRUE(outcome.ok()) << outcome.error;
  EXPECT_EQ(outcome.undoText, "Plan from the current posture");
  EXPECT_EQ(session.startPosture(), live);
  EXPECT_EQ(session.sceneTarget(), file.plan.target) << "the planned x^d stays";
  EXPECT_NE(session.status().find("Start posture"), std::string::npos) << session.status();
  ASSERT_EQ(session.mode(), RunMode::Trajectory);
  ASSERT_TRUE(session.trajectory().has_value());
  EXPECT_EQ(Eigen::VectorXd(session.trajectory()->history.q().col(0)), live);
  EXPECT_EQ(session.cursor(), 0);
  // Undo (the snapshot from before the edit) brings back the file's start and the live mode.
  ASSERT_TRUE(session.restore(before).empty());
  EXPECT_EQ(session.startPosture(), file.plan.initialPosture);
  EXPECT_EQ(session.mode(), RunMode::Live);
  EXPECT_EQ(session.livePosture(), live);
}

TEST(StartPosture, PlanFromTheCurrentPostureRefusesAPathItCannotStart) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.6")}).ok());
  ASSERT_TRUE(session.apply(edit::SetJointValue{1, 0.6}).ok());
  const Eigen::VectorXd start = session.startPosture();
  // A circle about the live arm's tip: fine from the start posture, of no radius from there.
  TrajectoryPath circle;
  circle.type = PathType::Circle;
  circle.centre = tipOf(session, session.livePosture());
  ASSERT_TRUE(session.apply(edit::SetPath{circle}).ok()) << session.status();
  const EditOutcome refused = session.apply(edit::StartFromLivePosture{});
  EXPECT_FALSE(refused.ok());
  EXPECT_NE(refused.error.find("path.centre"), std::string::npos) << refused.error;
  EXPECT_EQ(session.startPosture(), start);
}

TEST(StartPosture, OpeningASceneWithATrajectoryShowsItsRunPausedAtTheStart) {
  for (const char* name :
       {"example-2.6", "example-2.7", "example-2.8", "example-2.9", "problem-2.6a", "problem-2.6b",
        "problem-2.7", "compare-pinv-dls", "compare-joint-limits", "cyclic-repeatability",
        "draw-a-path", "polyline-around-obstacle"}) {
    SCOPED_TRACE(name);
    const Scenario file = shippedScenario(name);
    LabSession session;
    ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok()) << session.status();
    EXPECT_EQ(session.mode(), RunMode::Trajectory);
    ASSERT_TRUE(session.trajectory().has_value()) << session.status();
    EXPECT_FALSE(session.running());
    EXPECT_EQ(session.cursor(), 0);
    EXPECT_EQ(session.trajectory()->history.time(0), 0.0);
    EXPECT_EQ(session.posture(), file.plan.initialPosture);
    EXPECT_EQ(session.trajectory()->size(), file.plan.intervals + 1);
    EXPECT_EQ(session.ghosts().size(), file.variants.size());
  }
}

// The clock of the scene before (a rate example's, the default scene's live loop) does not
// carry over: the book's run waits for Space.
TEST(StartPosture, ASceneOpenedWhileTheClockRunsOpensPaused) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.2a")}).ok());
  session.setRunning(true);
  session.step(0.25);
  ASSERT_TRUE(session.running());
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.6")}).ok());
  EXPECT_EQ(session.mode(), RunMode::Trajectory);
  EXPECT_FALSE(session.running());
  EXPECT_EQ(session.cursor(), 0);
}

TEST(StartPosture, ARateExampleOpensInRatesMode) {
  for (const char* name : {"example-2.2a", "example-2.3", "example-2.4b", "example-2.5a"}) {
    SCOPED_TRACE(name);
    const Scenario file = shippedScenario(name);
    ASSERT_TRUE(file.velocity.has_value());
    LabSession session;
    ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
    EXPECT_EQ(session.mode(), RunMode::Rates);
    EXPECT_FALSE(session.trajectory().has_value());
    EXPECT_EQ(session.posture(), file.plan.initialPosture);
  }
}

TEST(StartPosture, AboveTheAutoReplanLimitOpeningWaitsForPlan) {
  Scenario file = shippedScenario("example-2.6");
  file.plan.intervals = kMaxAutoReplanIntervals + 1;
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  EXPECT_EQ(session.mode(), RunMode::Live);
  EXPECT_FALSE(session.trajectory().has_value());
  EXPECT_FALSE(session.planning());
  EXPECT_NE(session.status().find("press Plan"), std::string::npos) << session.status();
  EXPECT_NE(session.status().find(LabSession::waitsForPlan(file.plan.intervals)),
            std::string::npos);
}

TEST(StartPosture, AboveTheLimitPlanFromTheCurrentPostureSetsTheStartAndWaitsForPlan) {
  Scenario file = shippedScenario("example-2.6");
  file.plan.intervals = kMaxAutoReplanIntervals + 1;
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  ASSERT_TRUE(session.apply(edit::SetJointValue{1, 0.3}).ok());
  ASSERT_TRUE(session.apply(edit::StartFromLivePosture{}).ok());
  EXPECT_EQ(session.startPosture(), session.livePosture());
  EXPECT_FALSE(session.trajectory().has_value());
  EXPECT_EQ(session.mode(), RunMode::Live);
  EXPECT_NE(session.status().find("Start posture"), std::string::npos) << session.status();
  EXPECT_NE(session.status().find("press Plan"), std::string::npos) << session.status();
}

TEST(StartPosture, ANewSceneOpensOnARunFromItsPresetPosture) {
  for (const ArmPreset& preset : armPresets()) {
    SCOPED_TRACE(preset.key);
    LabSession session;
    ASSERT_TRUE(session.apply(edit::LoadScene{newScenario(preset)}).ok());
    ASSERT_EQ(session.mode(), RunMode::Trajectory);
    ASSERT_TRUE(session.trajectory().has_value());
    const TrajectoryResult& run = *session.trajectory();
    EXPECT_EQ(Eigen::VectorXd(run.history.q().col(0)), preset.posture);
    // The run goes somewhere: from the preset's tip to its target.
    const Eigen::Vector2d start = tipOf(session, preset.posture);
    EXPECT_GT((preset.target - start).norm(), 0.05);
    EXPECT_LT((tipOf(session, run.finalPosture()) - preset.target).norm(), 1e-3);
  }
}

TEST(StartPosture, AnArmEditKeepsTheStartPostureOfTheJointsThatRemain) {
  const Scenario file = shippedScenario("example-2.9");  // 3R, q_1 = (0, 0.5, 0.5)
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  dragLiveTarget(session, Eigen::Vector2d(0.9, 0.9), 0.3, 1.0);
  ASSERT_TRUE(session.setMode(RunMode::Trajectory).empty());
  // One more joint: the first three keep the file's start, the new one starts at 0 (inside its
  // limits, postureForArm()).
  ArmModel longer = session.model();
  longer.joints.push_back(longer.joints.back());
  longer.joints.back().limits.reset();
  ASSERT_TRUE(session.apply(edit::SetArm{longer}).ok()) << session.status();
  ASSERT_EQ(session.startPosture().size(), 4);
  EXPECT_EQ(Eigen::VectorXd(session.startPosture().head(3)), file.plan.initialPosture);
  EXPECT_EQ(session.startPosture()[3], 0.0);
  EXPECT_EQ(session.sceneTarget(), file.plan.target);
  // Trajectory mode plans the new arm's run from there at once.
  ASSERT_EQ(session.mode(), RunMode::Trajectory);
  ASSERT_TRUE(session.trajectory().has_value()) << session.status();
  EXPECT_EQ(Eigen::VectorXd(session.trajectory()->history.q().col(0)), session.startPosture());
  // One joint fewer: the remaining ones keep theirs.
  ArmModel shorter = file.problem.model;
  shorter.joints.pop_back();
  ASSERT_TRUE(session.apply(edit::SetArm{shorter}).ok()) << session.status();
  EXPECT_EQ(session.startPosture(), postureForArm(file.plan.initialPosture, shorter));
  EXPECT_EQ(session.livePosture().size(), 2);
}

TEST(StartPosture, ACirclePathIsPlacedFromTheStartPostureAfterTheLiveArmReachedTheTarget) {
  const Scenario file = shippedScenario("example-2.6");
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  // Let the live arm reach the target: its tip is then on the circle's centre.
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  ASSERT_TRUE(session.apply(edit::MoveTarget{file.plan.target.head<2>()}).ok());
  runFrames(session, 600);
  ASSERT_LT(testing::tipDistance(session, file.plan.target.head<2>()), 1e-3);
  TrajectoryPath circle;
  circle.type = PathType::Circle;
  circle.centre = session.sceneTarget().head<2>();
  const EditOutcome outcome = session.apply(edit::SetPath{circle});
  ASSERT_TRUE(outcome.ok()) << outcome.error;
  EXPECT_EQ(session.startPosture(), file.plan.initialPosture);
  ASSERT_TRUE(session.planTrajectory().empty()) << session.status();
  const TrajectoryResult& run = *session.trajectory();
  EXPECT_EQ(Eigen::VectorXd(run.history.q().col(0)), file.plan.initialPosture);
  EXPECT_EQ(session.pathStart(), tipOf(session, file.plan.initialPosture));
  // The circle goes through x_1 = f(q_1) and ends there.
  EXPECT_LT((tipOf(session, run.finalPosture()) - session.pathStart()).norm(), 1e-2);
}

TEST(StartPosture, ResetTakesTheLiveSandboxBackToTheStart) {
  const Scenario file = shippedScenario("example-2.6");
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{file}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  dragLiveTarget(session, Eigen::Vector2d(0.9, 0.9), 0.3, 1.0);
  ASSERT_TRUE(session.reset().ok());
  EXPECT_EQ(session.livePosture(), file.plan.initialPosture);
  EXPECT_EQ(session.liveTarget(), file.plan.target);
}

}  // namespace
}  // namespace redlab
