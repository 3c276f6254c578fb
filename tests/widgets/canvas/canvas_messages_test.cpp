// What the canvas says besides the scene: a refused edit or a failing method also shows as a
// banner on the canvas that fades, and the hover line never keeps the
// text of a scene or mode that is gone.
#include <gtest/gtest.h>

#include <QApplication>
#include <QImage>
#include <QMouseEvent>
#include <QTest>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"
#include "main_window.h"

namespace redlab::gui {
namespace {

// Short times so that the test sees the whole fade.
constexpr int kHoldMs = 150;
constexpr int kFadeMs = 150;

class CanvasMessagesTest : public ::testing::Test {
 protected:
  void SetUp() override {
    window_.resize(1280, 800);  // a projector
    window_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&window_));
    // The docks settle after the first show; the canvas's pictures are compared after that.
    QSize settled;
    for (int k = 0; k < 20 && settled != canvas().size(); ++k) {
      settled = canvas().size();
      QTest::qWait(50);
    }
    document().setRunning(false);
    canvas().setBannerTimes(kHoldMs, kFadeMs);
    QObject::connect(&canvas(), &ArmCanvas::hoverTextChanged,
                     [this](const QString& text) { hoverLine_ = text; });
  }
  SceneDocument& document() { return window_.document(); }
  ArmCanvas& canvas() { return *window_.canvas(); }
  // The pointer moved to `pixel` with no button held, as a hover.
  void hover(const QPointF& pixel) {
    QMouseEvent move(QEvent::MouseMove, pixel, canvas().mapToGlobal(pixel.toPoint()), Qt::NoButton,
                     Qt::NoButton, Qt::NoModifier);
    QApplication::sendEvent(&canvas(), &move);
  }
  // Whether the banner's box is drawn (its pixels differ from the canvas without it).
  QImage bannerArea(const QRect& box) { return canvas().grab().toImage().copy(box); }

  MainWindow window_;
  QString hoverLine_;
};

TEST_F(CanvasMessagesTest, ARefusedEditShowsABannerOnTheCanvasThatFades) {
  ASSERT_TRUE(canvas().bannerText().isEmpty());
  const QString problem = document().setObstacleRadius(0, -0.5);
  ASSERT_FALSE(problem.isEmpty());
  const QRect box = QRect(QPoint(0, 0), canvas().size());
  const QImage before = bannerArea(box);
  // The canvas asks for the radius (a wheel turn, a ring drag); the window refuses it.
  emit canvas().obstacleRadiusRequested(0, -0.5);
  EXPECT_TRUE(canvas().bannerText().contains(problem)) << canvas().bannerText().toStdString();
  EXPECT_TRUE(canvas().bannerText().startsWith("Refused")) << canvas().bannerText().toStdString();
  const QRectF banner = canvas().bannerRect();
  ASSERT_FALSE(banner.isEmpty());
  EXPECT_TRUE(QRectF(QPointF(0, 0), canvas().size()).contains(banner));
  EXPECT_NE(bannerArea(banner.toAlignedRect()), before.copy(banner.toAlignedRect()));
  // No modal: nothing waits for a click.
  EXPECT_EQ(QApplication::activeModalWidget(), nullptr);
  // Gone after the fade, and the canvas is drawn as before.
  QTest::qWait(kHoldMs + kFadeMs + 250);
  EXPECT_TRUE(canvas().bannerText().isEmpty());
  EXPECT_TRUE(canvas().bannerRect().isEmpty());
  EXPECT_EQ(bannerArea(box), before);
}

TEST_F(CanvasMessagesTest, TheBannerStaysOpaqueThenFades) {
  // Times with room for a busy machine: each check is far from the next change.
  canvas().setBannerTimes(300, 1500);
  canvas().showBanner("Refused: a test");
  const QRect box = canvas().bannerRect().toAlignedRect();
  const QImage opaque = bannerArea(box);
  QTest::qWait(100);
  EXPECT_EQ(bannerArea(box), opaque);  // still within the hold time
  QTest::qWait(950);                   // half way through the fade
  EXPECT_FALSE(canvas().bannerText().isEmpty());
  EXPECT_NE(bannerArea(box), opaque);
  QTest::qWait(1100);
  EXPECT_TRUE(canvas().bannerText().isEmpty());
}

TEST_F(CanvasMessagesTest, AFailingMethodShowsABannerWithItsReason) {
  // Example 2.2 b: the full-row-rank formula fails at the posture the example is built at.
  ASSERT_TRUE(window_.openScenario(":/scenarios/example-2.2b.json").isEmpty());
  ASSERT_TRUE(document().statusIsError());
  EXPECT_FALSE(canvas().bannerText().isEmpty());
  EXPECT_EQ(canvas().bannerText(), document().statusMessage());
  // It hides neither the legend nor the arm's tip (the arm stands straight up here).
  const QRectF banner = canvas().bannerRect();
  EXPECT_FALSE(banner.intersects(canvas().legendRect()));
  EXPECT_FALSE(banner.contains(canvas().jointPixel(document().model().dof())));
  EXPECT_FALSE(banner.contains(canvas().taskRatePixel()));
  // The same status again does not bring the banner back once it has faded.
  QTest::qWait(kHoldMs + kFadeMs + 250);
  EXPECT_TRUE(canvas().bannerText().isEmpty());
  document().step();
  EXPECT_TRUE(canvas().bannerText().isEmpty());
}

TEST_F(CanvasMessagesTest, TheHoverLineForgetsTheScenesThatAreGone) {
  // A velocity example: hovering the x-dot arrow's tip describes it.
  ASSERT_TRUE(window_.openScenario(":/scenarios/example-2.2a.json").isEmpty());
  ASSERT_EQ(document().mode(), RunMode::Rates);
  hover(canvas().taskRatePixel());
  ASSERT_TRUE(hoverLine_.contains("x-dot")) << hoverLine_.toStdString();
  // A trajectory scene has no x-dot arrow: the line must not still describe one, neither when
  // the scene is loaded nor once its trajectory is planned.
  ASSERT_TRUE(window_.openScenario(":/scenarios/example-2.9.json").isEmpty());
  ASSERT_NE(document().mode(), RunMode::Rates);
  EXPECT_FALSE(hoverLine_.contains("x-dot")) << hoverLine_.toStdString();
  ASSERT_TRUE(document().planTrajectory().isEmpty());
  ASSERT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_FALSE(hoverLine_.contains("x-dot")) << hoverLine_.toStdString();

  // Nor after a change of mode in the same scene.
  ASSERT_TRUE(window_.openScenario(":/scenarios/example-2.2a.json").isEmpty());
  hover(canvas().taskRatePixel());
  ASSERT_TRUE(hoverLine_.contains("x-dot")) << hoverLine_.toStdString();
  ASSERT_TRUE(document().setMode(RunMode::Live).isEmpty());
  EXPECT_FALSE(hoverLine_.contains("x-dot")) << hoverLine_.toStdString();
}

TEST_F(CanvasMessagesTest, TheHoverLineIsEmptiedWhenThePointerLeavesTheCanvas) {
  hover(canvas().targetPixel());
  ASSERT_TRUE(hoverLine_.contains("target")) << hoverLine_.toStdString();
  QEvent leave(QEvent::Leave);
  QApplication::sendEvent(&canvas(), &leave);
  EXPECT_TRUE(hoverLine_.isEmpty()) << hoverLine_.toStdString();
}

}  // namespace
}  // namespace redlab::gui
