// Run > Plan from the current posture: the one way to make the live posture the scene's start
// posture, one undo step that the status line names, and what Save then writes.
#include <gtest/gtest.h>

#include <QAction>
#include <QUndoStack>

#include "document/scene_undo.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

class PlanFromCurrentTest : public test::WindowTest {
 protected:
  QAction* planFromCurrent() { return window_.findChild<QAction*>("run-plan-from-current"); }
  QUndoStack& stack() { return window_.undo().stack(); }
};

TEST_F(PlanFromCurrentTest, IsOneUndoStepThatPlansFromTheLivePosture) {
  ASSERT_TRUE(window_.openScenario(":/scenarios/example-2.6.json").isEmpty());
  const Eigen::VectorXd fileStart = document().session().startPosture();
  ASSERT_TRUE(document().setMode(RunMode::Live).isEmpty());
  ASSERT_TRUE(document().setTarget({0.9, 1.1}).isEmpty());
  for (int k = 0; k < 60; ++k)
    document().step();
  const Eigen::VectorXd live = document().session().livePosture();
  ASSERT_GT((live - fileStart).norm(), 0.05);
  ASSERT_NE(planFromCurrent(), nullptr);
  const int steps = stack().count();
  planFromCurrent()->trigger();
  ASSERT_EQ(stack().count(), steps + 1);
  EXPECT_EQ(stack().undoText(), "Plan from the current posture");
  EXPECT_EQ(document().session().startPosture(), live);
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  ASSERT_TRUE(document().trajectory().has_value());
  EXPECT_EQ(Eigen::VectorXd(document().trajectory()->history.q().col(0)), live);
  EXPECT_TRUE(document().statusMessage().contains("Start posture"))
      << document().statusMessage().toStdString();
  EXPECT_EQ(document().currentScenario().plan.initialPosture, live) << "Save writes it";
  stack().undo();
  EXPECT_EQ(document().session().startPosture(), fileStart);
  EXPECT_EQ(document().currentScenario().plan.initialPosture, fileStart);
  EXPECT_EQ(stack().count(), steps + 1);
  stack().redo();
  EXPECT_EQ(document().session().startPosture(), live);
}

}  // namespace
}  // namespace redlab::gui
