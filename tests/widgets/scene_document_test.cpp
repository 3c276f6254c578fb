// The scene document: the one owner of the scene. Its requests are checked here without any
// widget; the widget tests drive the same requests through the canvas and the panels.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>

#include <fstream>

#include "redlab/kinematics.h"
#include "scenario_library.h"
#include "scene_document.h"

namespace redlab::gui {
namespace {

Eigen::Vector2d endEffectorPosition(const SceneDocument& document) {
  return document.endEffector().head<2>();
}

void runFrames(SceneDocument& document, int frames) {
  for (int k = 0; k < frames; ++k)
    document.step();
}

TEST(SceneDocument, OpensOnAReadyLiveScene) {
  SceneDocument document;
  EXPECT_EQ(document.mode(), RunMode::Live);
  EXPECT_EQ(document.model().dof(), 3);
  EXPECT_EQ(document.obstacles().size(), 1u);
  EXPECT_TRUE(document.taskEnabled(SceneTask::JointLimits));
  EXPECT_TRUE(document.taskEnabled(SceneTask::Obstacles));
  EXPECT_FALSE(document.statusMessage().isEmpty()) << "a hint for the first-time user";
  EXPECT_FALSE(document.statusIsError());
}

TEST(SceneDocument, LiveStepsFollowTheTarget) {
  SceneDocument document;
  ASSERT_TRUE(document.setTaskEnabled(SceneTask::Obstacles, false).isEmpty());
  QSignalSpy frames(&document, &SceneDocument::frameChanged);
  const Eigen::Vector2d target(0.7, 0.6);
  ASSERT_TRUE(document.setTarget(target).isEmpty());
  runFrames(document, 240);
  EXPECT_LT((endEffectorPosition(document) - target).norm(), 1e-3);
  EXPECT_GE(frames.count(), 240);
  EXPECT_FALSE(document.trace().empty());
  EXPECT_LE(document.trace().back().time - document.trace().front().time,
            SceneDocument::kTraceSeconds + 1e-9);
}

TEST(SceneDocument, ObstacleOnALinkIsReportedAndAvoidancePushesTheLinkOut) {
  SceneDocument document;
  runFrames(document, 120);
  // Put the obstacle on the middle of link 2 (0-based link 1).
  const Eigen::Matrix2Xd points = framePoints(document.model(), document.posture());
  const Eigen::Vector2d middle = 0.5 * (points.col(1) + points.col(2));
  ASSERT_TRUE(document.moveObstacle(0, middle).isEmpty());
  EXPECT_TRUE(document.collisions().anyOverlap);
  runFrames(document, 240);
  EXPECT_FALSE(document.collisions().anyOverlap)
      << "clearance " << document.collisions().minClearance << " link "
      << document.collisions().closestLink << " q " << document.posture().transpose()
      << " obstacle " << middle.transpose() << " status " << document.statusMessage().toStdString();
}

TEST(SceneDocument, WithoutAvoidanceTheLinkStaysInTheObstacle) {
  SceneDocument document;
  ASSERT_TRUE(document.setTaskEnabled(SceneTask::Obstacles, false).isEmpty());
  const Eigen::Matrix2Xd points = framePoints(document.model(), document.posture());
  ASSERT_TRUE(document.moveObstacle(0, 0.5 * (points.col(1) + points.col(2))).isEmpty());
  ASSERT_TRUE(document.setTarget(document.endEffector().head<2>()).isEmpty());
  runFrames(document, 120);
  EXPECT_TRUE(document.collisions().anyOverlap);
}

TEST(SceneDocument, Example29TrajectoryEndsAtTheCorePosture) {
  SceneDocument document;
  const Scenario scenario = readScenario(":/scenarios/example-2.9.json");
  ASSERT_TRUE(document.loadScenario(scenario).isEmpty());
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  ASSERT_EQ(document.mode(), RunMode::Trajectory);
  const TrajectoryResult core = runTrajectory(scenario.problem, scenario.plan);
  ASSERT_TRUE(document.trajectory().has_value());
  document.setCursor(document.trajectory()->size() - 1);
  EXPECT_LT((document.posture() - core.finalPosture()).cwiseAbs().maxCoeff(), 1e-12);
  // The book's printed answer (Eq. 2.122).
  EXPECT_NEAR(document.posture()[0], 0.1841, 5e-5);
  EXPECT_NEAR(document.posture()[1], 0.3668, 5e-5);
  EXPECT_NEAR(document.posture()[2], -0.4254, 5e-5);
}

TEST(SceneDocument, PlaybackAdvancesInRealTimeAndStopsAtTheEnd) {
  SceneDocument document;
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  const double dt = document.scenario().plan.period / document.scenario().plan.intervals;
  runFrames(document, 60);  // one second at 60 Hz
  EXPECT_NEAR(document.trajectory()->history.time[document.cursor()], 1.0, dt + 1e-9);
  document.stepCursor(-1000000);
  EXPECT_EQ(document.cursor(), 0);
  document.stepCursor(1);
  EXPECT_EQ(document.cursor(), 1);
}

TEST(SceneDocument, EditingTheSceneReRunsTheShownTrajectory) {
  SceneDocument document;
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  QSignalSpy reruns(&document, &SceneDocument::trajectoryChanged);
  const Eigen::Vector2d moved(0.7, 0.65);
  ASSERT_TRUE(document.setTarget(moved).isEmpty());
  EXPECT_EQ(reruns.count(), 1);
  EXPECT_FALSE(document.statusIsError()) << document.statusMessage().toStdString();
  const Eigen::VectorXd last = document.trajectory()->finalPosture();
  EXPECT_LT((forwardKinematics(document.model(), last, TaskSpace::Position) - moved).norm(), 1e-3);
}

TEST(SceneDocument, BadFileLeavesTheSceneUntouched) {
  SceneDocument document;
  const Scenario before = document.scenario();
  QTemporaryDir directory;
  const QString path = directory.filePath("broken.json");
  std::ofstream(path.toStdString()) << R"({"version": 1, "name": "broken", "arm": "PRR",
    "initial_posture": [0, 0.5], "target": [1, 0]})";
  const QString problem = document.loadScenarioFile(path);
  EXPECT_TRUE(problem.contains("broken.json")) << problem.toStdString();
  EXPECT_TRUE(document.statusIsError());
  EXPECT_EQ(toJson(document.scenario()), toJson(before));
}

TEST(SceneDocument, RefusesBadParametersWithTheFieldName) {
  SceneDocument document;
  ResolverSettings settings = document.settings();
  settings.lambda = -1.0;
  settings.method = Method::DampedLeastSquares;
  EXPECT_TRUE(document.setSettings(settings).contains("lambda"));
  EXPECT_EQ(document.settings().method, Method::ConfigurationControl);
  EXPECT_FALSE(document.setObstacleRadius(0, -0.1).isEmpty());
  EXPECT_FALSE(document.setPlan(10.0, 0, 2.0, Integrator::Euler).isEmpty());
  EXPECT_FALSE(document.setJointLimits(1, JointLimits{1.0, -1.0, 0.1}).isEmpty());
}

TEST(SceneDocument, FailingMethodKeepsThePostureAndSaysWhy) {
  SceneDocument document;
  // The augmented method needs exactly n - m = 1 task row; two tasks give 3 + 3 rows.
  ASSERT_TRUE(document.setMethod(Method::Augmented).isEmpty());
  const Eigen::VectorXd before = document.posture();
  document.step();
  EXPECT_TRUE(document.statusIsError());
  EXPECT_TRUE(document.statusMessage().contains("posture is kept"));
  EXPECT_EQ(document.posture(), before);
  EXPECT_TRUE(document.posture().allFinite());
}

TEST(SceneDocument, JointLimitAvoidanceChangesFormWithTheMethod) {
  SceneDocument document;
  ASSERT_TRUE(document.setMethod(Method::NullSpace).isEmpty());
  EXPECT_TRUE(document.taskEnabled(SceneTask::JointLimits));
  EXPECT_TRUE(document.scenario().cost.has_value()) << "the p-norm cost of Eq. 2.88";
  ASSERT_TRUE(document.setMethod(Method::ConfigurationControl).isEmpty());
  EXPECT_FALSE(document.scenario().cost.has_value());
  EXPECT_TRUE(document.taskEnabled(SceneTask::JointLimits));
}

TEST(SceneDocument, SnapshotRestoresAnEditedSceneAndSavesTheCurrentPosture) {
  SceneDocument document;
  QSignalSpy edits(&document, &SceneDocument::edited);
  const SceneSnapshot before = document.snapshot();
  ASSERT_TRUE(document.moveObstacle(0, Eigen::Vector2d(0.3, 0.9)).isEmpty());
  ASSERT_TRUE(document.setMethod(Method::DampedLeastSquares).isEmpty());
  EXPECT_GE(edits.count(), 2);
  const int editsBefore = edits.count();
  ASSERT_TRUE(document.restore(before).isEmpty());
  EXPECT_EQ(edits.count(), editsBefore) << "restoring is not itself an edit";
  EXPECT_EQ(document.obstacles()[0].centre, before.scenario.obstacles[0].centre);
  EXPECT_EQ(document.settings().method, Method::ConfigurationControl);
  // The saved scenario starts where the arm is now.
  document.step();
  const Scenario saved = document.currentScenario();
  EXPECT_EQ(saved.plan.initialPosture, document.posture());
  const Scenario reread = parseScenario(toJson(saved), "<saved>");
  EXPECT_EQ(toJson(reread), toJson(saved));
}

TEST(SceneDocument, EveryBuiltInExampleLoads) {
  const std::vector<ExampleEntry> examples = builtInExamples();
  EXPECT_EQ(examples.size(), 17u);
  SceneDocument document;
  for (const ExampleEntry& entry : examples) {
    SCOPED_TRACE(entry.name.toStdString());
    EXPECT_TRUE(document.loadScenario(readScenario(entry.resource)).isEmpty());
    EXPECT_FALSE(entry.description.isEmpty());
  }
}

}  // namespace
}  // namespace redlab::gui
