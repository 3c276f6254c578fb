// Edits as values: each is validated and applied whole or not at all through LabSession::apply,
// names itself for the undo menu, and the scene comes back from a snapshot.
#include <gtest/gtest.h>

#include <cmath>

#include "redlab/session/lab_defaults.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::shippedScenario;

TEST(SessionEdits, EveryEditNamesItself) {
  EXPECT_EQ(editName(edit::MoveObstacle{}), "Move obstacle");
  EXPECT_EQ(editName(edit::ResizeObstacle{}), "Resize obstacle");
  EXPECT_EQ(editName(edit::MoveTarget{}), "Move target");
  EXPECT_EQ(editName(edit::SetTaskEnabled{}), "Switch task");
  EXPECT_EQ(editName(edit::SetMethod{}), "Change method");
  EXPECT_EQ(editName(edit::LoadScene{}), "Open scene");
  LabSession session;
  EXPECT_EQ(session.apply(edit::ResizeObstacle{0, 0.2}).undoText, "Resize obstacle");
}

// The frame's Box2D check uses the obstacle's body: the file's body_radius, or r_o - 0.02 m,
// which follows the radius when the surface of influence is resized.
TEST(SessionEdits, TheObstacleBodyIsTheFilesOrFollowsTheRadius) {
  LabSession session;
  ASSERT_FALSE(session.collisions().pairs.empty());
  EXPECT_DOUBLE_EQ(session.collisions().pairs[0].obstacleBodyRadius, 0.12 - kLabLinkThickness);
  ASSERT_TRUE(session.apply(edit::ResizeObstacle{0, 0.2}).ok());
  EXPECT_DOUBLE_EQ(session.collisions().pairs[0].obstacleBodyRadius, 0.2 - kLabLinkThickness);

  Scenario scenario = defaultLabScenario();
  scenario.obstacles[0].bodyRadius = 0.05;
  ASSERT_TRUE(session.apply(edit::LoadScene{scenario}).ok());
  EXPECT_DOUBLE_EQ(session.collisions().pairs[0].obstacleBodyRadius, 0.05);
  ASSERT_TRUE(session.apply(edit::ResizeObstacle{0, 0.3}).ok());
  EXPECT_DOUBLE_EQ(session.collisions().pairs[0].obstacleBodyRadius, 0.05);
  // The surface of influence cannot shrink inside the body.
  const EditOutcome inside = session.apply(edit::ResizeObstacle{0, 0.04});
  EXPECT_FALSE(inside.ok());
  EXPECT_NE(inside.error.find("body"), std::string::npos) << inside.error;
  EXPECT_DOUBLE_EQ(session.obstacles()[0].radius, 0.3);
  EXPECT_TRUE(session.apply(edit::ResizeObstacle{0, 0.05}).ok()) << "r_b = r_o is allowed";
}

TEST(SessionEdits, RefusedEditsNameTheFieldAndLeaveTheSceneUntouched) {
  LabSession session;
  const SceneSnapshot before = session.snapshot();
  ResolverSettings settings = session.settings();
  settings.lambda = -1.0;
  settings.method = Method::DampedLeastSquares;
  const EditOutcome lambda = session.apply(edit::SetSettings{settings});
  EXPECT_NE(lambda.error.find("lambda"), std::string::npos) << lambda.error;
  EXPECT_NE(session.apply(edit::ResizeObstacle{0, -0.1}).error.find("radius"), std::string::npos);
  EXPECT_NE(session.apply(edit::MoveObstacle{3, Eigen::Vector2d::Zero()}).error.find("O4"),
            std::string::npos);
  EXPECT_NE(session.apply(edit::SetPlan{10.0, 0, 2.0, Integrator::Euler}).error.find("N"),
            std::string::npos);
  EXPECT_FALSE(session.apply(edit::SetJointLimits{1, JointLimits{1.0, -1.0, 0.1}}).ok());
  EXPECT_FALSE(session.apply(edit::SetJointLimits{9, std::nullopt}).ok());
  EXPECT_FALSE(session.apply(edit::MoveTarget{Eigen::Vector2d(INFINITY, 0.0)}).ok());
  EXPECT_FALSE(session.apply(edit::TurnTarget{0.3}).ok()) << "a position task has no phi";
  EXPECT_FALSE(session.apply(edit::SetPosture{Eigen::Vector2d(0.1, 0.2)}).ok());
  EXPECT_FALSE(session.apply(edit::SetTaskWeight{SessionTask::Obstacles, 0.0}).ok());
  EXPECT_FALSE(session.apply(edit::SetRecoveryGain{SessionTask::Obstacles, -1.0}).ok());
  EXPECT_FALSE(session.apply(edit::SetCostParameters{1.0, 1.0}).ok());
  EXPECT_TRUE(sameSnapshot(session.snapshot(), before));
}

TEST(SessionEdits, AnUnusableSceneIsRefusedAndSaidInTheStatus) {
  LabSession session;
  Scenario broken = session.scenario();
  broken.plan.initialPosture = Eigen::Vector2d(0.0, 0.5);
  const EditOutcome outcome = session.apply(edit::LoadScene{broken});
  EXPECT_FALSE(outcome.ok());
  EXPECT_TRUE(session.statusIsError());
  EXPECT_NE(session.status().find("not changed"), std::string::npos);
  EXPECT_EQ(session.posture().size(), 3);
}

TEST(SessionEdits, JointLimitAvoidanceChangesFormWithTheMethod) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::NullSpace}).ok());
  EXPECT_TRUE(session.taskEnabled(SessionTask::JointLimits));
  ASSERT_TRUE(session.scenario().cost.has_value()) << "the p-norm cost of Eq. 2.88";
  EXPECT_EQ(session.scenario().cost->p, kDefaultCostP);
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::ConfigurationControl}).ok());
  EXPECT_FALSE(session.scenario().cost.has_value());
  EXPECT_TRUE(session.taskEnabled(SessionTask::JointLimits));
}

TEST(SessionEdits, ADerivedCostFollowsTheLimitsAndAFilesCostKeepsItsNumbers) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::NullSpace}).ok());
  ASSERT_TRUE(session.apply(edit::SetJointLimits{1, JointLimits{-1.0, 1.2, 0.1}}).ok());
  EXPECT_DOUBLE_EQ(session.scenario().cost->centre[1], 0.1);
  EXPECT_DOUBLE_EQ(session.scenario().cost->range[1], 2.2);
  // Example 2.8's cost is the file's own: the limits are not where its centre is.
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.8")}).ok());
  ASSERT_TRUE(session.scenario().cost.has_value());
  const ScenarioCost written = *session.scenario().cost;
  ASSERT_TRUE(session.apply(edit::SetJointLimits{0, JointLimits{-0.5, 0.5, 0.05}}).ok());
  EXPECT_EQ(session.scenario().cost->centre, written.centre);
  EXPECT_EQ(session.scenario().cost->range, written.range);
}

TEST(SessionEdits, TaskParametersLiveInTheScenarioOnly) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetCriticalPointRule{CriticalPointRule::InfiniteLine}).ok());
  ASSERT_TRUE(session.apply(edit::SetRecoveryGain{SessionTask::Obstacles, 0.5}).ok());
  EXPECT_EQ(session.criticalPointRule(), CriticalPointRule::InfiniteLine);
  EXPECT_EQ(session.recoveryGain(SessionTask::Obstacles), 0.5);
  // A saved and re-read scene has them: there is no other copy to forget.
  const Scenario reread = parseScenario(toJson(session.currentScenario()), "<saved>");
  LabSession other;
  ASSERT_TRUE(other.apply(edit::LoadScene{reread}).ok());
  EXPECT_EQ(other.criticalPointRule(), CriticalPointRule::InfiniteLine);
  EXPECT_EQ(other.recoveryGain(SessionTask::Obstacles), 0.5);
  ASSERT_TRUE(session.apply(edit::SetTaskWeight{SessionTask::JointLimits, 20.0}).ok());
  EXPECT_EQ(session.taskWeight(SessionTask::JointLimits), 20.0);
}

TEST(SessionEdits, ObstaclesAreAddedAndRemovedWithoutRebuildingForAMove) {
  LabSession session;
  const AdditionalTask* avoidance = session.scenario().problem.tasks.back().get();
  ASSERT_TRUE(session.apply(edit::MoveObstacle{0, Eigen::Vector2d(0.4, 0.9)}).ok());
  EXPECT_EQ(session.scenario().problem.tasks.back().get(), avoidance);
  session.takeChanges();
  ASSERT_TRUE(session.apply(edit::AddObstacle{Eigen::Vector2d(0.2, -0.6), 0.1}).ok());
  EXPECT_TRUE(session.takeChanges() & kSceneChanged);
  ASSERT_EQ(session.obstacles().size(), 2u);
  EXPECT_TRUE(session.obstacles()[1].links.empty()) << "guards every link";
  EXPECT_EQ(session.collisions().pairs.size(), 2u * 3u);
  ASSERT_TRUE(session.apply(edit::RemoveObstacle{0}).ok());
  EXPECT_EQ(session.obstacles()[0].centre, Eigen::Vector2d(0.2, -0.6));
}

TEST(SessionEdits, SnapshotRestoresAnEditedSceneAndSavesTheStartPosture) {
  LabSession session;
  const SceneSnapshot before = session.snapshot();
  ASSERT_TRUE(session.apply(edit::MoveObstacle{0, Eigen::Vector2d(0.3, 0.9)}).ok());
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::DampedLeastSquares}).ok());
  EXPECT_FALSE(sameSnapshot(session.snapshot(), before));
  ASSERT_TRUE(session.restore(before).empty());
  EXPECT_TRUE(sameSnapshot(session.snapshot(), before));
  EXPECT_EQ(session.settings().method, Method::ConfigurationControl);
  // The saved scenario starts at the scene's start posture, not where the live arm went.
  const Eigen::VectorXd start = session.startPosture();
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.8, 0.6)}).ok());
  runFrames(session, 10);
  ASSERT_NE(session.livePosture(), start);
  const Scenario saved = session.currentScenario();
  EXPECT_EQ(saved.plan.initialPosture, start);
  EXPECT_EQ(saved.plan.target, before.scenario.plan.target);
  const Scenario reread = parseScenario(toJson(saved), "<saved>");
  EXPECT_TRUE(sameScenario(reread, saved));
}

TEST(SessionEdits, ResetBringsBackTheInitialPostureAndTarget) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::MoveTarget{Eigen::Vector2d(0.8, 0.6)}).ok());
  runFrames(session, 60);
  const EditOutcome outcome = session.reset();
  ASSERT_TRUE(outcome.ok());
  EXPECT_EQ(outcome.undoText, "Reset scene");
  EXPECT_EQ(session.posture(), session.scenario().plan.initialPosture);
  EXPECT_EQ(session.target(), session.scenario().plan.target);
  EXPECT_TRUE(session.trace().empty());
}

TEST(SessionEdits, EveryShippedScenarioLoadsAndRunsAFrame) {
  LabSession session;
  for (const std::string& file : listScenarioFiles()) {
    SCOPED_TRACE(file);
    const Scenario scenario = loadScenarioFile(file);
    ASSERT_TRUE(session.apply(edit::LoadScene{scenario}).ok());
    EXPECT_TRUE(sameScenario(session.scenario(), scenario));
    session.step();
    EXPECT_TRUE(session.posture().allFinite());
  }
}

}  // namespace
}  // namespace redlab
