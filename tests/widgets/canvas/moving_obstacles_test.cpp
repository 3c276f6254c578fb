// Moving obstacles in the live loop: Box2D moves them inside the walls, the avoidance task
// sees their velocity (Eq. 2.106), and a flick of the mouse throws one.
#include <gtest/gtest.h>

#include <QApplication>
#include <QMouseEvent>
#include <QTest>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"

namespace redlab::gui {
namespace {

TEST(MovingObstacles, GlideInsideTheWallsAndReachTheTask) {
  SceneDocument document;
  const Eigen::Vector2d start = document.obstacles()[0].centre;
  const AdditionalTask* avoidance = document.scenario().problem.tasks.back().get();
  ASSERT_TRUE(document.setObstacleVelocity(0, Eigen::Vector2d(0.0, 0.4)).isEmpty());
  ASSERT_TRUE(document.anyObstacleMoving());
  for (int k = 0; k < 30; ++k)
    document.step();
  const Obstacle& moved = document.obstacles()[0];
  EXPECT_NEAR(moved.centre.y() - start.y(), 0.4 * 0.5, 1e-3) << "half a second at 0.4 m/s";
  // The solver reads the obstacles where they are at every step (Eq. 2.106), so the task
  // objects built at load serve on: nothing was rebuilt while the obstacle moved.
  EXPECT_EQ(document.scenario().problem.tasks.back().get(), avoidance);
  // Ten seconds later it is still inside the walls.
  for (int k = 0; k < 600; ++k)
    document.step();
  const ObstacleMotion& walls = document.obstacleMotion();
  EXPECT_LE(document.obstacles()[0].centre.y() + document.obstacles()[0].radius,
            walls.upper().y() + 1e-3);
  EXPECT_GE(document.obstacles()[0].centre.y() - document.obstacles()[0].radius,
            walls.lower().y() - 1e-3);
  EXPECT_TRUE(document.posture().allFinite());
}

TEST(MovingObstacles, AFlickThrowsAnObstacleAndAGrabStopsIt) {
  SceneDocument document;
  document.setRunning(false);
  ArmCanvas canvas(document);
  canvas.resize(900, 700);
  canvas.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&canvas));
  QObject::connect(&canvas, &ArmCanvas::obstacleMoveRequested, &document,
                   [&document](int i, const Eigen::Vector2d& c) { document.moveObstacle(i, c); });
  QObject::connect(
      &canvas, &ArmCanvas::obstacleVelocityRequested, &document,
      [&document](int i, const Eigen::Vector2d& v) { document.setObstacleVelocity(i, v); });
  const QPoint from = canvas.obstaclePixel(0).toPoint();
  QTest::mousePress(&canvas, Qt::LeftButton, Qt::NoModifier, from);
  QPoint at = from;
  for (int s = 1; s <= 6; ++s) {
    QTest::qWait(10);
    at = from + QPoint(-8 * s, 0);  // leftward, 8 px every 10 ms
    QMouseEvent move(QEvent::MouseMove, at, canvas.mapToGlobal(at), Qt::NoButton, Qt::LeftButton,
                     Qt::NoModifier);
    QApplication::sendEvent(&canvas, &move);
  }
  QTest::mouseRelease(&canvas, Qt::LeftButton, Qt::NoModifier, at);
  const Eigen::Vector2d thrown = document.obstacles()[0].velocity;
  EXPECT_LT(thrown.x(), -0.05) << "thrown to the left";
  EXPECT_NEAR(thrown.y(), 0.0, 1e-9);
  // Grabbing it again stops it in the hand; held still and released, it stays at rest.
  QTest::mousePress(&canvas, Qt::LeftButton, Qt::NoModifier, canvas.obstaclePixel(0).toPoint());
  EXPECT_EQ(document.obstacles()[0].velocity, Eigen::Vector2d::Zero());
  QTest::qWait(150);
  QTest::mouseRelease(&canvas, Qt::LeftButton, Qt::NoModifier, canvas.obstaclePixel(0).toPoint());
  EXPECT_EQ(document.obstacles()[0].velocity, Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace redlab::gui
