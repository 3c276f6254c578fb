// CanvasGestures without a widget: each transition of the canvas's mouse state machine, seen
// through a host that records what the machine asked of it.
#include <gtest/gtest.h>

#include <QPointF>
#include <QRectF>

#include <string>
#include <vector>

#include "canvas/canvas_gestures.h"
#include "canvas/view_transform.h"

namespace redlab::gui {
namespace {

// Records the machine's requests as words, and answers its questions from its fields.
class RecordingHost final : public GestureHost {
 public:
  QRectF legend{600, 10, 200, 150};
  QRectF handleArea{100, 100, 20, 20};  ///< Where a press finds a handle
  std::vector<std::string> calls;
  std::vector<Eigen::Vector2d> finished;
  QPointF panned{};

  QRectF legendBox() const override { return legend; }
  bool grabHandle(const QPointF& pixel) override {
    calls.push_back(handleArea.contains(pixel) ? "grab" : "miss");
    return handleArea.contains(pixel);
  }
  void dragHandle(const QPointF&) override { calls.push_back("drag"); }
  void dropHandle(const QPointF&) override { calls.push_back("drop"); }
  void panStarted(bool grip) override { calls.push_back(grip ? "pan grip" : "pan"); }
  void panBy(const QPointF& delta) override {
    panned += delta;
    calls.push_back("pan by");
  }
  void panEnded() override { calls.push_back("pan end"); }
  void legendGrabbed() override { calls.push_back("legend grab"); }
  void legendMoved() override { calls.push_back("legend move"); }
  void legendDropped(const QRectF& box) override {
    dropped = box;
    calls.push_back("legend drop");
  }
  void hover(const QPointF&) override { calls.push_back("hover"); }
  void drawingChanged(bool on) override { calls.push_back(on ? "drawing on" : "drawing off"); }
  void strokeChanged() override { calls.push_back("stroke"); }
  void strokeFinished(std::vector<Eigen::Vector2d> stroke) override {
    finished = std::move(stroke);
    calls.push_back("stroke done");
  }
  void doubleClicked(const QPointF&) override { calls.push_back("double click"); }
  void wheelTurned(double, const QPointF&) override { calls.push_back("wheel"); }

  QRectF dropped{};
};

class CanvasGesturesTest : public ::testing::Test {
 protected:
  std::vector<std::string> calls() const { return host_.calls; }

  ViewTransform view_;
  CanvasGestures gestures_{view_};
  RecordingHost host_;
};

using Calls = std::vector<std::string>;

TEST_F(CanvasGesturesTest, MovesWithNothingHeldHover) {
  gestures_.move({10, 10}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Idle);
  EXPECT_EQ(gestures_.lastPixel(), QPointF(10, 10));
  EXPECT_EQ(calls(), Calls({"hover"}));
}

TEST_F(CanvasGesturesTest, LeftPressOnAHandleDragsItUntilItsRelease) {
  gestures_.press(Qt::LeftButton, {110, 110}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::DraggingHandle);
  EXPECT_TRUE(gestures_.holding());
  gestures_.move({130, 140}, host_);
  // Another button's release does not let go of the handle.
  gestures_.release(Qt::RightButton, {130, 140}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::DraggingHandle);
  gestures_.release(Qt::LeftButton, {131, 141}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Idle);
  EXPECT_EQ(calls(), Calls({"grab", "drag", "drop"}));
}

TEST_F(CanvasGesturesTest, LeftPressOnEmptyCanvasPans) {
  gestures_.press(Qt::LeftButton, {300, 300}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Panning);
  gestures_.move({310, 295}, host_);
  gestures_.move({320, 290}, host_);
  EXPECT_EQ(host_.panned, QPointF(20, -10));
  gestures_.release(Qt::LeftButton, {320, 290}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Idle);
  EXPECT_EQ(calls(), Calls({"miss", "pan grip", "pan by", "pan by", "pan end"}));
}

TEST_F(CanvasGesturesTest, MiddlePressPansEvenOverAHandle) {
  gestures_.press(Qt::MiddleButton, {110, 110}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Panning);
  // A left press meanwhile starts nothing; the left release ends nothing.
  gestures_.press(Qt::LeftButton, {110, 110}, host_);
  gestures_.release(Qt::LeftButton, {110, 110}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Panning);
  gestures_.release(Qt::MiddleButton, {110, 110}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Idle);
  EXPECT_EQ(calls(), Calls({"pan", "pan end"}));
}

TEST_F(CanvasGesturesTest, TheLegendIsCarriedByWhereItWasTakenAndDropped) {
  gestures_.press(Qt::LeftButton, {650, 20}, host_);  // 50 right, 10 down of its corner
  EXPECT_EQ(gestures_.state(), Gesture::DraggingLegend);
  gestures_.move({100, 400}, host_);
  EXPECT_EQ(gestures_.legendTopLeft(), QPointF(50, 390));
  host_.legend.moveTopLeft(gestures_.legendTopLeft());  // as the canvas reports it while carried
  gestures_.release(Qt::LeftButton, {100, 400}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Idle);
  EXPECT_EQ(host_.dropped.topLeft(), QPointF(50, 390));
  EXPECT_EQ(gestures_.lastPixel(), QPointF(100, 400));
  EXPECT_EQ(calls(), Calls({"legend grab", "legend move", "legend drop"}));
}

TEST_F(CanvasGesturesTest, RightPressIsNoGesture) {
  gestures_.press(Qt::RightButton, {300, 300}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Idle);
  EXPECT_TRUE(calls().empty());
}

TEST_F(CanvasGesturesTest, DrawingAwaitsAPressThenStrokesUntilTheRelease) {
  gestures_.setDrawing(true, host_);
  EXPECT_EQ(gestures_.state(), Gesture::AwaitingStroke);
  EXPECT_TRUE(gestures_.drawing());
  gestures_.move({200, 200}, host_);  // no hover while drawing
  gestures_.press(Qt::LeftButton, {200, 200}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Stroking);
  gestures_.move({201, 200}, host_);  // closer than kStrokeSpacing: no point
  gestures_.move({210, 200}, host_);
  gestures_.move({220, 205}, host_);
  EXPECT_EQ(gestures_.stroke().size(), 3u);
  gestures_.release(Qt::LeftButton, {230, 210}, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Idle);
  EXPECT_FALSE(gestures_.drawing());
  EXPECT_TRUE(gestures_.stroke().empty());
  ASSERT_EQ(host_.finished.size(), 4u);
  EXPECT_TRUE(host_.finished.front().isApprox(view_.toWorld(QPointF(200, 200))));
  EXPECT_TRUE(host_.finished.back().isApprox(view_.toWorld(QPointF(230, 210))));
  // Drawing is off before the path is asked for, so the menu's check follows at once.
  EXPECT_EQ(calls(), Calls({"drawing on", "stroke", "stroke", "drawing off", "stroke done"}));
}

TEST_F(CanvasGesturesTest, DrawingOffDropsAStrokeUnderWay) {
  gestures_.setDrawing(true, host_);
  gestures_.press(Qt::LeftButton, {200, 200}, host_);
  gestures_.move({240, 200}, host_);
  gestures_.setDrawing(false, host_);
  EXPECT_EQ(gestures_.state(), Gesture::Idle);
  EXPECT_TRUE(gestures_.stroke().empty());
  gestures_.release(Qt::LeftButton, {250, 200}, host_);
  EXPECT_EQ(calls(), Calls({"drawing on", "stroke", "drawing off"}));
}

TEST_F(CanvasGesturesTest, DrawingOnWhileAHandleIsHeldLetsGoOfItFirst) {
  gestures_.press(Qt::LeftButton, {110, 110}, host_);
  gestures_.setDrawing(true, host_);
  EXPECT_EQ(gestures_.state(), Gesture::AwaitingStroke);
  gestures_.release(Qt::LeftButton, {110, 110}, host_);  // the handle's: nothing more
  EXPECT_EQ(gestures_.state(), Gesture::AwaitingStroke);
  EXPECT_EQ(calls(), Calls({"grab", "drop", "drawing on"}));
}

TEST_F(CanvasGesturesTest, DoubleClickWaitsForNoButtonHeldTheWheelNever) {
  gestures_.doubleClick({300, 300}, host_);
  gestures_.press(Qt::LeftButton, {300, 300}, host_);
  gestures_.doubleClick({300, 300}, host_);
  gestures_.wheel(1.0, {300, 300}, host_);
  EXPECT_EQ(calls(), Calls({"double click", "miss", "pan grip", "wheel"}));
}

}  // namespace
}  // namespace redlab::gui
