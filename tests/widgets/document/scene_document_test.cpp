// The scene document, the Qt adapter over LabSession: what it adds to the session is checked
// here (signals, the frame timer, the status as a QString, files and built-in examples). The
// session's behaviour itself is tested without Qt in tests/core/session/.
#include <gtest/gtest.h>

#include <QSignalSpy>
#include <QTemporaryDir>

#include <fstream>

#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"
#include "shipped_scenarios.h"

namespace redlab::gui {
namespace {

void runFrames(SceneDocument& document, int frames) {
  for (int k = 0; k < frames; ++k)
    document.step();
}

TEST(SceneDocument, ForwardsEachFrameAsASignal) {
  SceneDocument document;
  QSignalSpy frames(&document, &SceneDocument::frameChanged);
  QSignalSpy edits(&document, &SceneDocument::edited);
  ASSERT_TRUE(document.setTarget(Eigen::Vector2d(0.7, 0.6)).isEmpty());
  ASSERT_EQ(edits.count(), 1);
  EXPECT_EQ(edits.at(0).at(0).toString(), "Move target");
  runFrames(document, 30);
  EXPECT_GE(frames.count(), 31) << "one per frame, one for the edit";
  EXPECT_EQ(edits.count(), 1) << "frames are not edits";
  EXPECT_EQ(document.trace().size(), 30u);
}

TEST(SceneDocument, TheTimerFollowsTheSessionsClock) {
  SceneDocument document;
  QSignalSpy running(&document, &SceneDocument::runningChanged);
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  document.setRunning(true);
  EXPECT_TRUE(document.running());
  ASSERT_EQ(running.count(), 1);
  // Playback past the end stops the clock; the document's timer stops with it.
  document.setCursor(document.trajectory()->size() - 2);
  for (int k = 0; k < 5 && document.running(); ++k)
    document.step();
  EXPECT_FALSE(document.running());
  EXPECT_EQ(running.count(), 2);
}

TEST(SceneDocument, RefusedRequestsSayWhyAndEmitNoEdit) {
  SceneDocument document;
  QSignalSpy edits(&document, &SceneDocument::edited);
  ResolverSettings settings = document.settings();
  settings.lambda = -1.0;
  settings.method = Method::DampedLeastSquares;
  EXPECT_TRUE(document.setSettings(settings).contains("lambda"));
  EXPECT_TRUE(document.setObstacleRadius(0, -0.1).contains("radius"));
  EXPECT_EQ(edits.count(), 0);
  EXPECT_EQ(document.settings().method, Method::ConfigurationControl);
}

TEST(SceneDocument, RestoringIsNotAnEditAndBeforeLastEditIsWhatWasShown) {
  SceneDocument document;
  QSignalSpy edits(&document, &SceneDocument::edited);
  runFrames(document, 3);
  const SceneSnapshot shown = document.snapshot();
  ASSERT_TRUE(document.moveObstacle(0, Eigen::Vector2d(0.3, 0.9)).isEmpty());
  EXPECT_TRUE(sameSnapshot(document.beforeLastEdit(), shown));
  ASSERT_TRUE(document.restore(shown).isEmpty());
  EXPECT_EQ(edits.count(), 1);
  EXPECT_EQ(document.obstacles()[0].centre, shown.scenario.obstacles[0].centre);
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

TEST(SceneDocument, EveryBuiltInExampleLoads) {
  const std::vector<ExampleEntry> examples = builtInExamples();
  EXPECT_EQ(examples.size(), samples::kShippedScenarios.size());
  SceneDocument document;
  for (const ExampleEntry& entry : examples) {
    SCOPED_TRACE(entry.name.toStdString());
    EXPECT_TRUE(document.loadScenario(readScenario(entry.resource)).isEmpty());
    EXPECT_FALSE(entry.description.isEmpty());
  }
}

}  // namespace
}  // namespace redlab::gui
