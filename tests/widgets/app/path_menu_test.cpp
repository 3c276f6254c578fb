// Path > Circle and its cycles in the window: the Cycles submenu ticks the scene's K (after a
// load and an undo too), a K that N is no multiple of rounds N up and says so, a circle that
// leaves the reach is shrunk and said, a large N says which click it waits for, and an undo
// leaves no stale arm in the status line.
#include <gtest/gtest.h>

#include <QAction>
#include <QPushButton>
#include <QTest>
#include <QUndoStack>

#include <string>

#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "panels/run_controls.h"
#include "redlab/kinematics/arm_reach.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/session/lab_session.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using test::WindowTest;

constexpr int kPathMenuTimeoutMs = 20000;

QAction* menuAction(const QWidget& window, const QString& name) {
  return window.findChild<QAction*>(name);
}

// The K whose action is ticked, or 0 for none (and -1 if more than one is).
int tickedCycles(const QWidget& window) {
  int ticked = 0;
  for (int k : {1, 2, 3, 5}) {
    QAction* cycles = menuAction(window, QString("path-cycles-%1").arg(k));
    EXPECT_NE(cycles, nullptr);
    if (cycles && cycles->isChecked())
      ticked = ticked == 0 ? k : -1;
  }
  return ticked;
}

bool planSettled(const SceneDocument& document) {
  return QTest::qWaitFor([&] { return !document.planning(); }, kPathMenuTimeoutMs);
}

TEST_F(WindowTest, TheCyclesMenuTicksTheScenesK) {
  ASSERT_TRUE(window_.openScenario(":/scenarios/cyclic-repeatability.json").isEmpty());
  const int k = document().scenario().plan.path.cycles;
  EXPECT_TRUE(menuAction(window_, QString("path-cycles-%1").arg(k))->isCheckable());
  EXPECT_EQ(tickedCycles(window_), k);
  menuAction(window_, "path-cycles-2")->trigger();
  ASSERT_TRUE(planSettled(document()));
  EXPECT_EQ(document().scenario().plan.path.cycles, 2);
  EXPECT_EQ(tickedCycles(window_), 2);
  window_.undo().stack().undo();
  ASSERT_TRUE(planSettled(document()));
  EXPECT_EQ(document().scenario().plan.path.cycles, k);
  EXPECT_EQ(tickedCycles(window_), k);
  // A line has no cycles: none is ticked, and a click on one is refused and not ticked.
  menuAction(window_, "path-line")->trigger();
  ASSERT_TRUE(planSettled(document()));
  EXPECT_EQ(tickedCycles(window_), 0);
  menuAction(window_, "path-cycles-3")->trigger();
  EXPECT_EQ(tickedCycles(window_), 0);
}

TEST_F(WindowTest, ACyclesChoiceThatNIsNoMultipleOfRoundsNUpAndSaysSo) {
  ASSERT_TRUE(window_.openScenario(":/scenarios/cyclic-repeatability.json").isEmpty());
  const int before = document().scenario().plan.intervals;
  ASSERT_NE(before % 3, 0);
  menuAction(window_, "path-cycles-3")->trigger();
  ASSERT_TRUE(planSettled(document()));
  const int after = document().scenario().plan.intervals;
  EXPECT_EQ(after % 3, 0);
  EXPECT_LT(after - 3, before);
  EXPECT_TRUE(document().statusMessage().contains(QString::number(after)))
      << document().statusMessage().toStdString();
  EXPECT_EQ(document().scenario().plan.path.cycles, 3);
  EXPECT_TRUE(document().trajectory().has_value());
}

TEST_F(WindowTest, PathCircleShrinksACircleThatLeavesTheReach) {
  // A 3R arm whose target lies a quarter turn round the base from the tip: the circle around
  // it through x_1 has its far side beyond the reach.
  Scenario scene = parseScenario(R"({"version": 1, "name": "3R", "arm": {"joints": [
      {"type": "R", "length": 0.5}, {"type": "R", "length": 0.5},
      {"type": "R", "length": 0.5}]}, "initial_posture": [0.2, 0.6, 0.6],
      "method": {"name": "pinv"}, "target": [0, 1]})",
                                 "<3R>");
  const Eigen::Vector2d start =
      forwardKinematics(scene.problem.model, scene.plan.initialPosture, TaskSpace::Position)
          .head<2>();
  scene.plan.target = Eigen::Vector2d(0.9 * Eigen::Vector2d(-start.y(), start.x()));
  ASSERT_TRUE(document().loadScenario(scene).isEmpty());
  ASSERT_TRUE(planSettled(document()));
  menuAction(window_, "path-circle")->trigger();
  ASSERT_TRUE(planSettled(document()));
  const TrajectoryPath& circle = document().scenario().plan.path;
  ASSERT_EQ(circle.type, PathType::Circle);
  const double radius = (start - circle.centre).norm();
  EXPECT_LE(circle.centre.norm() + radius, reachAnnulus(document().model()).outer + 1e-9);
  EXPECT_GT(radius, 0.05);
  EXPECT_TRUE(document().statusMessage().contains("leaves the reach"))
      << document().statusMessage().toStdString();
  EXPECT_TRUE(document().trajectory().has_value());
}

TEST_F(WindowTest, AboveTheAutoReplanLimitPlanAndTheStatusSayWhatTheyWaitFor) {
  ASSERT_TRUE(window_.openScenario(":/scenarios/example-2.6.json").isEmpty());
  ASSERT_TRUE(planSettled(document()));
  ASSERT_EQ(document().mode(), RunMode::Trajectory);
  const TrajectoryPlan plan = document().scenario().plan;
  const int large = 2 * kMaxAutoReplanIntervals;
  ASSERT_TRUE(document().setPlan(plan.period, large, plan.deceleration, plan.integrator).isEmpty());
  const QString waits = QString::fromStdString(LabSession::waitsForPlan(large));
  EXPECT_TRUE(waits.startsWith(QString("N = %1: press Plan (").arg(large))) << waits.toStdString();
  EXPECT_TRUE(document().statusMessage().contains(waits))
      << document().statusMessage().toStdString();
  QPushButton* planButton = window_.runControls()->planButton();
  EXPECT_TRUE(planButton->toolTip().contains(waits)) << planButton->toolTip().toStdString();
  // The shortcut the sentence names is the one that plans.
  const QKeySequence named(QString::fromLatin1(kPlanShortcut));
  bool found = false;
  for (QAction* each : window_.findChildren<QAction*>())
    found = found || each->shortcut() == named;
  EXPECT_TRUE(found) << "no action has " << kPlanShortcut;
}

TEST_F(WindowTest, AfterAnUndoTheStatusDescribesTheArmAsItNowIs) {
  const int joints = document().model().dof();
  ArmModel longer = document().model();
  longer.joints.push_back(Joint{JointType::Revolute, 0.2, std::nullopt});
  ASSERT_TRUE(document().setArm(longer).isEmpty());
  ASSERT_TRUE(planSettled(document()));
  EXPECT_TRUE(document().statusMessage().contains(QString("%1 joints").arg(joints + 1)))
      << document().statusMessage().toStdString();
  window_.undo().stack().undo();
  ASSERT_TRUE(planSettled(document()));
  EXPECT_EQ(document().model().dof(), joints);
  EXPECT_FALSE(document().statusMessage().contains(QString("%1 joints").arg(joints + 1)))
      << document().statusMessage().toStdString();
}

}  // namespace
}  // namespace redlab::gui
