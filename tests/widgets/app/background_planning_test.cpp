// A long plan does not hold the window: Example 2.9 with N = 10^6 plans on
// the document's worker thread, the run controls show its progress and a Cancel button, the
// event loop and the live loop go on, and an edit meanwhile leads to the edited scene's run.
#include <gtest/gtest.h>

#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QTimer>

#include <memory>

#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "panels/run_controls.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

constexpr int kLongIntervals = 1'000'000;
// The machine is slow and shared: a run of 10^6 steps gets minutes, not seconds.
constexpr int kRunTimeoutMs = 300'000;

/// Loads Example 2.9 into `document` with N = kLongIntervals, without its lesson, whose first
/// step would plan a run of its own.
void loadLongExample(SceneDocument& document) {
  Scenario scene = readScenario(":/scenarios/example-2.9.json");
  scene.lesson.reset();
  ASSERT_TRUE(document.loadScenario(scene).isEmpty());
  const TrajectoryPlan& plan = document.scenario().plan;
  ASSERT_TRUE(
      document.setPlan(plan.period, kLongIntervals, plan.deceleration, plan.integrator).isEmpty());
}

bool waitUntilPlanned(const SceneDocument& document) {
  return QTest::qWaitFor([&] { return !document.planning(); }, kRunTimeoutMs);
}

class BackgroundPlanningTest : public test::WindowTest {
 protected:
  void SetUp() override {
    test::WindowTest::SetUp();
    loadLongExample(document());
  }
  RunControls& controls() { return *window_.runControls(); }
};

TEST_F(BackgroundPlanningTest, ALongPlanReturnsAtOnceAndTheWindowGoesOnUntilCancel) {
  // The example opened on its run of N = 1000; a posture edit takes the arm live and drops
  // it, so that the long plan is asked for from live mode, with no run on screen.
  ASSERT_TRUE(document().setPosture(document().session().startPosture()).isEmpty());
  // Ticks of a timer while the plan runs: the GUI thread's event loop turns.
  int ticksWhilePlanning = 0;
  QTimer ticker;
  ticker.setInterval(20);
  QObject::connect(&ticker, &QTimer::timeout, [&] {
    if (document().planning())
      ++ticksWhilePlanning;
  });
  ticker.start();
  document().setRunning(true);  // the live loop, too

  ASSERT_TRUE(document().planTrajectory().isEmpty()) << document().statusMessage().toStdString();
  ASSERT_TRUE(document().planning());
  EXPECT_EQ(document().mode(), RunMode::Live) << "live mode goes on until the run lands";
  EXPECT_TRUE(document().statusMessage().startsWith("Planning"));
  EXPECT_EQ(document().planStepsTotal(), kLongIntervals + 1);
  EXPECT_TRUE(controls().planProgress()->isVisible());
  EXPECT_TRUE(controls().cancelPlanButton()->isVisible());

  const double liveTimeBefore = document().liveTime();
  EXPECT_TRUE(QTest::qWaitFor([&] { return ticksWhilePlanning >= 3; }, kRunTimeoutMs));
  EXPECT_TRUE(
      QTest::qWaitFor([&] { return controls().planProgress()->value() > 0; }, kRunTimeoutMs))
      << "the bar counts the steps planned";
  ASSERT_TRUE(document().planning()) << "a run of 10^6 steps is still going";
  EXPECT_GT(document().liveTime(), liveTimeBefore) << "the live loop ran meanwhile";

  QSignalSpy planningEnded(&document(), &SceneDocument::planningChanged);
  QTest::mouseClick(controls().cancelPlanButton(), Qt::LeftButton);
  ASSERT_TRUE(waitUntilPlanned(document()));
  EXPECT_FALSE(document().trajectory().has_value());
  EXPECT_EQ(document().statusMessage(), "Planning cancelled");
  EXPECT_FALSE(document().statusIsError());
  EXPECT_EQ(document().mode(), RunMode::Live);
  EXPECT_GE(planningEnded.count(), 1);
  EXPECT_FALSE(controls().planProgress()->isVisible());
  EXPECT_FALSE(controls().cancelPlanButton()->isVisible());
}

TEST_F(BackgroundPlanningTest, AnUncancelledPlanEndsWithItsRunInstalled) {
  QSignalSpy runs(&document(), &SceneDocument::trajectoryChanged);
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  ASSERT_TRUE(document().planning());
  ASSERT_TRUE(waitUntilPlanned(document()));
  ASSERT_TRUE(document().trajectory().has_value()) << document().statusMessage().toStdString();
  EXPECT_EQ(document().trajectory()->size(), kLongIntervals + 1);
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_TRUE(document().statusMessage().startsWith("Trajectory of 1000000 steps"))
      << document().statusMessage().toStdString();
  EXPECT_EQ(runs.count(), 1);
  EXPECT_FALSE(controls().planProgress()->isVisible());
  EXPECT_EQ(controls().timeline()->maximum(), kLongIntervals);
}

TEST_F(BackgroundPlanningTest, AnEditWhilePlanningLeadsToTheEditedScenesRunNeverTheStaleOne) {
  QSignalSpy runs(&document(), &SceneDocument::trajectoryChanged);
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  ASSERT_TRUE(QTest::qWaitFor([&] { return document().planStepsDone() > 0; }, kRunTimeoutMs));
  const Eigen::Vector2d movedTarget = document().target().head<2>() + Eigen::Vector2d(0.0, 0.1);
  ASSERT_TRUE(document().setTarget(movedTarget).isEmpty());
  EXPECT_TRUE(document().planning()) << "the edit plans again";
  ASSERT_TRUE(waitUntilPlanned(document()));
  ASSERT_TRUE(document().trajectory().has_value()) << document().statusMessage().toStdString();
  EXPECT_EQ(runs.count(), 1) << "the stale run was never installed";
  EXPECT_EQ(document().plannedTarget().head<2>(), movedTarget);
  EXPECT_LT((document().trajectory()->finalTaskPosition().head<2>() - movedTarget).norm(), 1e-3);
}

TEST(BackgroundPlanningDocument, ADocumentGoneWhilePlanningLeavesNoWorkBehind) {
  auto document = std::make_unique<SceneDocument>();
  loadLongExample(*document);
  ASSERT_TRUE(document->planTrajectory().isEmpty());
  ASSERT_TRUE(document->planning());
  // The destructor cancels and joins the worker; a queued outcome it may have posted must die
  // with the document rather than be delivered to it (a crash here, under the sanitizers a
  // report).
  document.reset();
  QTest::qWait(200);
}

}  // namespace
}  // namespace redlab::gui
