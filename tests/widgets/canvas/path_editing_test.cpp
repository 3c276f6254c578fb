// Paths and link lengths made on the canvas: Path > Draw turns a stroke into a polyline the run
// follows, its points and a circle's centre and size are dragged, the joint plot shows the drift
// of a circle run, the rate plot the bounds of sns, and with the Arm tab in front a link's end
// sets its length. Each gesture is one undo step.
#include <gtest/gtest.h>

#include <QAction>
#include <QTabWidget>
#include <QTest>
#include <QUndoStack>

#include <qcustomplot.h>

#include <cmath>

#include "canvas/arm_canvas.h"
#include "canvas/path_handles.h"
#include "canvas_drag.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "plots/plot_panel.h"
#include "redlab/motion/path_simplification.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using test::dragOnWidget;
using test::WindowTest;

constexpr int kPathRunTimeoutMs = 20000;

QAction* namedAction(const QWidget& window, const char* name) {
  return window.findChild<QAction*>(name);
}

bool plannedAlong(const SceneDocument& document) {
  return QTest::qWaitFor([&] { return !document.planning(); }, kPathRunTimeoutMs) &&
         document.trajectory().has_value();
}

// A wavy stroke across the canvas's middle, pressed, moved in many small steps and released.
void drawStroke(ArmCanvas& canvas, const QPointF& from, double width) {
  QTest::mousePress(&canvas, Qt::LeftButton, Qt::NoModifier, from.toPoint());
  constexpr int kMoves = 300;
  QPoint at;
  for (int s = 1; s <= kMoves; ++s) {
    const double u = static_cast<double>(s) / kMoves;
    at = (from + QPointF(width * u, 30.0 * std::sin(4.0 * 3.14159 * u))).toPoint();
    QMouseEvent move(QEvent::MouseMove, at, canvas.mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(&canvas, &move);
  }
  QTest::mouseRelease(&canvas, Qt::LeftButton, Qt::NoModifier, at);
}

TEST_F(WindowTest, ADrawnPathIsThinnedPlannedAndUndoneInOneStep) {
  ArmCanvas& canvas = *window_.canvas();
  const int steps = window_.undo().stack().count();
  QAction* draw = namedAction(window_, "path-draw");
  ASSERT_NE(draw, nullptr);
  draw->trigger();
  ASSERT_TRUE(canvas.drawingPath());
  // From the end-effector to the right, within the PRR arm's reach.
  const QPointF tip = canvas.view().toPixels(document().endEffector().head<2>());
  drawStroke(canvas, tip, canvas.view().toPixels(0.5));
  EXPECT_FALSE(canvas.drawingPath());
  EXPECT_FALSE(draw->isChecked());
  const TrajectoryPath& path = document().scenario().plan.path;
  ASSERT_EQ(path.type, PathType::Polyline);
  EXPECT_GE(path.points.size(), 4u);  // two periods of a wave need several corners
  EXPECT_LE(path.points.size(), static_cast<std::size_t>(kMaxDrawnPathPoints));
  // The app planned the run along it, and the run follows it.
  ASSERT_TRUE(plannedAlong(document())) << document().statusMessage().toStdString();
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_EQ(document().session().plannedPath().size(), path.points.size() + 1);
  EXPECT_EQ(window_.undo().stack().count(), steps + 1);
  window_.undo().stack().undo();
  EXPECT_EQ(document().scenario().plan.path.type, PathType::Line);
}

TEST_F(WindowTest, EscapeGivesUpDrawingAndAClickIsNoPath) {
  ArmCanvas& canvas = *window_.canvas();
  namedAction(window_, "path-draw")->trigger();
  QTest::keyClick(&canvas, Qt::Key_Escape);
  EXPECT_FALSE(canvas.drawingPath());
  namedAction(window_, "path-draw")->trigger();
  const QPoint middle(canvas.width() / 2, canvas.height() / 2);
  QTest::mouseClick(&canvas, Qt::LeftButton, Qt::NoModifier, middle);
  EXPECT_FALSE(canvas.drawingPath());
  EXPECT_EQ(document().scenario().plan.path.type, PathType::Line);
  EXPECT_NE(canvas.bannerText().indexOf("drag"), -1) << canvas.bannerText().toStdString();
}

TEST_F(WindowTest, APathPointDragMovesThatPointAndReRunsTheRun) {
  ASSERT_TRUE(window_.openScenario(":/scenarios/draw-a-path.json").isEmpty());
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  ASSERT_TRUE(plannedAlong(document()));
  ArmCanvas& canvas = *window_.canvas();
  canvas.fitToScene();
  const Eigen::Vector2d before = document().scenario().plan.path.points[1];
  const QPointF from = canvas.view().toPixels(before);
  EXPECT_EQ(canvas.handleAt(from).kind, CanvasHandle::Kind::PathVertex);
  EXPECT_EQ(canvas.handleAt(from).index, 1);
  const int steps = window_.undo().stack().count();
  dragOnWidget(canvas, from, from + QPointF(-30, 20));
  const Eigen::Vector2d after = document().scenario().plan.path.points[1];
  EXPECT_NEAR((after - before).x(), canvas.view().toWorld(-30.0), canvas.view().toWorld(1.0));
  EXPECT_NEAR((after - before).y(), canvas.view().toWorld(-20.0), canvas.view().toWorld(1.0));
  ASSERT_TRUE(plannedAlong(document()));
  EXPECT_EQ(document().session().plannedPath()[2], after);
  EXPECT_EQ(window_.undo().stack().count(), steps + 1);
}

TEST_F(WindowTest, ACircleAroundTheTargetIsResizedByItsFarPointAndShowsItsDrift) {
  ASSERT_TRUE(window_.openScenario(":/scenarios/cyclic-repeatability.json").isEmpty());
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  ASSERT_TRUE(plannedAlong(document()));
  ArmCanvas& canvas = *window_.canvas();
  canvas.fitToScene();
  const TrajectoryPath circle = document().scenario().plan.path;
  ASSERT_EQ(circle.type, PathType::Circle);
  const Eigen::Vector2d start = document().session().pathStart();
  const double radius = (start - circle.centre).norm();
  // The far point, opposite x_1, dragged outwards: the circle grows about x_1.
  const Eigen::Vector2d far = 2.0 * circle.centre - start;
  const QPointF from = canvas.view().toPixels(far);
  EXPECT_EQ(canvas.handleAt(from).kind, CanvasHandle::Kind::CircleRadius);
  const Eigen::Vector2d outwards = (far - start).normalized();
  const QPointF to = canvas.view().toPixels(far + 0.05 * outwards);
  dragOnWidget(canvas, from, to);
  const TrajectoryPath grown = document().scenario().plan.path;
  EXPECT_NEAR((start - grown.centre).norm(), radius + 0.025, canvas.view().toWorld(1.5));
  ASSERT_TRUE(plannedAlong(document()));
  // Two cycles: the joint plot has the drift curve, 0 at the start.
  namedAction(window_, "path-cycles-2")->trigger();
  ASSERT_TRUE(plannedAlong(document()));
  EXPECT_EQ(document().scenario().plan.path.cycles, 2);
  PlotPanel& plots = *window_.plotPanel();
  plots.refreshNow();
  QCustomPlot* joints = plots.plot(PlotKind::JointPositions);
  const int driftGraph = document().model().dof();
  ASSERT_GT(joints->graphCount(), driftGraph);
  EXPECT_NE(joints->graph(driftGraph)->name().indexOf("drift"), -1);
  ASSERT_GT(joints->graph(driftGraph)->data()->size(), 2);
  EXPECT_DOUBLE_EQ(joints->graph(driftGraph)->data()->begin()->value, 0.0);
  // Circle around the target from a line: centred on the target.
  namedAction(window_, "path-line")->trigger();
  EXPECT_EQ(document().scenario().plan.path.type, PathType::Line);
}

// A planned circle or polyline ignores the target, so its marker offers no drag (a lecturer
// dragged it and nothing changed); the straight line's end is the target, which drags.
TEST_F(WindowTest, OnlyTheStraightLineOffersTheTargetInTrajectoryMode) {
  ASSERT_TRUE(window_.openScenario(":/scenarios/cyclic-repeatability.json").isEmpty());
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  ASSERT_EQ(document().mode(), RunMode::Trajectory);
  ArmCanvas& canvas = *window_.canvas();
  canvas.fitToScene();
  const auto targetPixel = [&] { return canvas.view().toPixels(document().target().head<2>()); };
  ASSERT_EQ(document().scenario().plan.path.type, PathType::Circle);
  EXPECT_NE(canvas.handleAt(targetPixel()).kind, CanvasHandle::Kind::Target);
  ASSERT_TRUE(window_.openScenario(":/scenarios/draw-a-path.json").isEmpty());
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  canvas.fitToScene();
  ASSERT_EQ(document().scenario().plan.path.type, PathType::Polyline);
  // The last point sits under the target and is what a press there takes.
  EXPECT_EQ(canvas.handleAt(targetPixel()).kind, CanvasHandle::Kind::PathVertex);
  namedAction(window_, "path-line")->trigger();
  ASSERT_EQ(document().scenario().plan.path.type, PathType::Line);
  EXPECT_EQ(canvas.handleAt(targetPixel()).kind, CanvasHandle::Kind::Target);
}

TEST_F(WindowTest, TheRatePlotOfSnsShowsItsBounds) {
  ASSERT_TRUE(window_.openScenario(":/scenarios/compare-sns-dls.json").isEmpty());
  const Eigen::VectorXd bounds = document().scenario().problem.settings.rateBounds;
  ASSERT_GT(bounds.size(), 0);
  PlotPanel& plots = *window_.plotPanel();
  plots.refreshNow();
  QCustomPlot* rates = plots.plot(PlotKind::JointRates);
  // After the scene's n rate curves: one pair of lines, +-0.4 (the bound every joint shares).
  const int n = document().model().dof();
  ASSERT_GE(rates->graphCount(), n + 2);
  EXPECT_NE(rates->graph(n)->name().indexOf("rate bound"), -1);
  for (int g = n; g < n + 2; ++g) {
    const QSharedPointer<QCPGraphDataContainer> data = rates->graph(g)->data();
    ASSERT_GT(data->size(), 1);
    EXPECT_DOUBLE_EQ(data->constBegin()->value, g == n ? bounds[0] : -bounds[0]);
    EXPECT_DOUBLE_EQ(data->constBegin()->value, (data->constEnd() - 1)->value);
  }
  // No ghost copies them: the ghosts' curves follow, one set per ghost.
  EXPECT_EQ(rates->graphCount(), n + 2 + n * static_cast<int>(document().ghosts().size()));
}

TEST_F(WindowTest, WithTheArmTabInFrontALinkEndSetsItsLength) {
  ArmCanvas& canvas = *window_.canvas();
  EXPECT_FALSE(canvas.armEditing());
  window_.showArmEditor();
  ASSERT_TRUE(canvas.armEditing());
  const int steps = window_.undo().stack().count();
  // The PRR arm: link 3 ends at the tip, its handle just past it; drag it 40 px back along the
  // link.
  const Eigen::VectorXd q = document().posture();
  const QPointF handle =
      canvas.view().toPixels(LinkLengthHandle::position(document(), canvas.view(), 2));
  ASSERT_EQ(canvas.handleAt(handle).kind, CanvasHandle::Kind::LinkLength);
  ASSERT_EQ(canvas.handleAt(handle).index, 2);
  const double angle = q[1] + q[2];
  const QPointF back(-40.0 * std::cos(angle), 40.0 * std::sin(angle));  // y is down on screen
  const double before = document().model().joints[2].length;
  dragOnWidget(canvas, handle, handle + back);
  EXPECT_NEAR(document().model().joints[2].length, before - canvas.view().toWorld(40.0),
              canvas.view().toWorld(1.5));
  EXPECT_EQ(window_.undo().stack().count(), steps + 1);
  // Another tab: the ends are plain joints again.
  for (QTabWidget* tabs : window_.findChildren<QTabWidget*>())
    if (tabs->indexOf(window_.armEditor()) >= 0)
      tabs->setCurrentIndex(0);
  EXPECT_FALSE(canvas.armEditing());
}

}  // namespace
}  // namespace redlab::gui
