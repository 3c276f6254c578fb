// The canvas on a projector: the legend can be hidden (L, View > Legend) and carried to any
// corner, Fit keeps the arm and the target clear of it, and the joint-rate labels never cover
// a link or a joint.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QImage>
#include <QMenu>
#include <QMenuBar>
#include <QSettings>
#include <QTest>

#include <cmath>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_style.h"
#include "canvas/label_placement.h"
#include "canvas_drag.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "redlab/kinematics/kinematics.h"
#include "sample_arms.h"

namespace redlab::gui {
namespace {

const Qt::Corner kCorners[] = {Qt::TopLeftCorner, Qt::TopRightCorner, Qt::BottomLeftCorner,
                               Qt::BottomRightCorner};

// The screen size of what Fit must keep clear: the joints' circles and the target's cross.
constexpr double kJointReach = 14.0;
constexpr double kTargetReach = 20.0;

class CanvasLegendTest : public ::testing::Test {
 protected:
  void SetUp() override {
    document_.setRunning(false);
    canvas_.resize(900, 600);
    canvas_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&canvas_));
  }

  // The canvas at `size` (presentation or not), fitted, with the legend in `corner`.
  void fitAt(const QSize& size, bool presentation, Qt::Corner corner) {
    canvas_.resize(size);
    canvas_.setPresentation(presentation);
    canvas_.setLegendCorner(corner);
    canvas_.fitToScene();
  }

  // Fails the test for every joint and the target that lies under the legend or at its edge.
  void expectClearOfTheLegend(const std::string& where) {
    const QRectF legend = canvas_.legendRect();
    ASSERT_FALSE(legend.isEmpty()) << where;
    for (int joint = 0; joint <= document_.model().dof(); ++joint)
      EXPECT_GE(pointRectDistance(canvas_.jointPixel(joint), legend), kJointReach)
          << where << ": joint " << joint;
    EXPECT_GE(pointRectDistance(canvas_.targetPixel(), legend), kTargetReach) << where;
  }

  SceneDocument document_;
  ArmCanvas canvas_{document_};
};

TEST_F(CanvasLegendTest, FitKeepsTheArmAndTheTargetClearOfTheLegendInEveryCorner) {
  // The live trap's corner: a target far up and right, where the legend
  // sat; and Example 2.9's trajectory scene with its obstacle.
  ASSERT_TRUE(document_.setTarget(Eigen::Vector2d(2.4, 1.1)).isEmpty());
  // The projector's shapes: F5 at 1280 x 800 leaves a wide, low canvas; 1024 x 700 a small one.
  const QSize sizes[] = {{900, 290}, {700, 300}, {620, 560}, {1100, 430}};
  for (int scene = 0; scene < 2; ++scene) {
    if (scene == 1) {
      ASSERT_TRUE(document_.loadScenarioFile(":/scenarios/example-2.9.json").isEmpty());
    }
    for (const QSize& size : sizes)
      for (bool presentation : {false, true})
        for (Qt::Corner corner : kCorners) {
          fitAt(size, presentation, corner);
          expectClearOfTheLegend("scene " + std::to_string(scene) + ", " +
                                 std::to_string(size.width()) + " x " +
                                 std::to_string(size.height()) + (presentation ? ", F5" : "") +
                                 ", corner " + std::to_string(static_cast<int>(corner)));
        }
  }
}

TEST_F(CanvasLegendTest, WithTheLegendHiddenFitUsesTheWholeCanvas) {
  fitAt({900, 290}, true, Qt::TopRightCorner);
  const double withLegend = canvas_.view().scale();
  canvas_.setLegendVisible(false);
  EXPECT_TRUE(canvas_.legendRect().isEmpty());
  canvas_.fitToScene();
  EXPECT_GE(canvas_.view().scale(), withLegend);
  canvas_.setLegendVisible(true);
}

TEST_F(CanvasLegendTest, HidingTheLegendTakesItOffTheCanvas) {
  canvas_.setLegendCorner(Qt::TopRightCorner);
  canvas_.fitToScene();
  const QRect box = canvas_.legendRect().toAlignedRect();
  ASSERT_FALSE(box.isEmpty());
  const QImage shown = canvas_.grab().toImage().copy(box);
  canvas_.setLegendVisible(false);
  EXPECT_FALSE(canvas_.legendVisible());
  EXPECT_TRUE(canvas_.legendRect().isEmpty());
  const QImage hidden = canvas_.grab().toImage().copy(box);
  EXPECT_NE(shown, hidden);
  canvas_.setLegendVisible(true);
  EXPECT_EQ(canvas_.grab().toImage().copy(box), shown);
  // The menu's check box follows the canvas, and the canvas follows the menu.
  QMenu* menu = canvas_.legendMenu();
  ASSERT_NE(menu, nullptr);
  QAction* show = menu->actions().value(0);
  ASSERT_NE(show, nullptr);
  EXPECT_TRUE(show->isChecked());
  show->trigger();
  EXPECT_FALSE(canvas_.legendVisible());
  canvas_.setLegendVisible(true);
  EXPECT_TRUE(show->isChecked());
}

TEST_F(CanvasLegendTest, TheLegendIsCarriedToTheCornerItIsDroppedNear) {
  canvas_.setLegendCorner(Qt::TopRightCorner);
  canvas_.fitToScene();
  const Eigen::Vector2d target = document_.target().head<2>();
  const QRectF before = canvas_.legendRect();
  // Dropped left of the middle and low: bottom left.
  test::dragOnWidget(canvas_, before.center(),
                     QPointF(0.3 * canvas_.width(), 0.8 * canvas_.height()));
  EXPECT_EQ(canvas_.legendCorner(), Qt::BottomLeftCorner);
  const QRectF after = canvas_.legendRect();
  EXPECT_LT(after.left(), 20.0);
  EXPECT_GT(after.bottom(), 0.8 * canvas_.height());
  // Above the scale bar, which keeps the bottom-left corner.
  EXPECT_LT(after.bottom(), canvas_.height() - 50.0);
  // The drag moved the legend, not the scene; the fitted view followed it.
  EXPECT_EQ(document_.target().head<2>(), target);
  expectClearOfTheLegend("dropped bottom left");
  // And back: top right.
  test::dragOnWidget(canvas_, after.center(), QPointF(canvas_.width() - 5, 5));
  EXPECT_EQ(canvas_.legendCorner(), Qt::TopRightCorner);
  EXPECT_EQ(canvas_.legendRect(), before);
  expectClearOfTheLegend("dropped top right");
}

TEST_F(CanvasLegendTest, MovingTheLegendKeepsAViewTheUserPannedOrZoomed) {
  canvas_.setLegendCorner(Qt::TopRightCorner);
  canvas_.fitToScene();
  // A pan: dragging empty canvas (left middle, where nothing is).
  test::dragOnWidget(canvas_, QPointF(15, canvas_.height() / 2),
                     QPointF(45, canvas_.height() / 2 + 20));
  const QPointF panned = canvas_.view().origin();
  canvas_.setLegendCorner(Qt::BottomRightCorner);
  EXPECT_EQ(canvas_.view().origin(), panned);
  canvas_.setLegendVisible(false);
  EXPECT_EQ(canvas_.view().origin(), panned);
  canvas_.setLegendVisible(true);
  canvas_.setLegendCorner(Qt::TopRightCorner);
  // Fit again, and the legend's changes follow the view again.
  canvas_.fitToScene();
  const QPointF fitted = canvas_.view().origin();
  canvas_.setLegendCorner(Qt::TopLeftCorner);
  EXPECT_NE(canvas_.view().origin(), fitted);
  expectClearOfTheLegend("moved after a fit");
  canvas_.setLegendCorner(Qt::TopRightCorner);
}

TEST_F(CanvasLegendTest, ThePressOnTheLegendGrabsNothingUnderIt) {
  canvas_.setLegendCorner(Qt::TopRightCorner);
  canvas_.fitToScene();
  // Pan the target under the legend: the legend is on top, so a press there takes the legend.
  const QPointF into = canvas_.legendRect().center() - canvas_.targetPixel();
  test::dragOnWidget(canvas_, QPointF(20, canvas_.height() / 2),
                     QPointF(20, canvas_.height() / 2) + into);
  ASSERT_TRUE(canvas_.legendRect().contains(canvas_.targetPixel()));
  EXPECT_EQ(canvas_.handleAt(canvas_.targetPixel()), CanvasHandle{});
}

// The boxes of the joint-rate labels against the links (as thick as drawn) and the joints.
void expectLabelsClearOfTheArm(const ArmCanvas& canvas, const SceneDocument& document,
                               bool presentation, const std::string& where) {
  const int dof = document.model().dof();
  const style::Sizes sizes = style::sizes(presentation);
  const double halfLink =
      0.5 * std::max(sizes.link, canvas.view().toPixels(SceneDocument::kLinkThickness));
  const std::vector<QRectF>& labels = canvas.jointLabelRects();
  ASSERT_FALSE(labels.empty()) << where << ": no joint-rate label drawn";
  for (const QRectF& label : labels) {
    for (int link = 0; link < dof; ++link) {
      const bool prismatic = document.model().joints[link].type == JointType::Prismatic;
      EXPECT_GT(segmentRectDistance(canvas.jointPixel(link), canvas.jointPixel(link + 1), label),
                halfLink + (prismatic ? 3.0 : 0.0))
          << where << ": a label covers link " << link + 1;
    }
    for (int joint = 0; joint <= dof; ++joint) {
      // Revolute joints are circles, prismatic ones squares of side 2.4 r, the tip a ring.
      const bool prismatic =
          joint < dof && document.model().joints[joint].type == JointType::Prismatic;
      const double reach = (joint == dof ? 1.3 : prismatic ? 1.7 : 1.0) * sizes.joint;
      EXPECT_GT(pointRectDistance(canvas.jointPixel(joint), label), reach)
          << where << ": a label covers joint " << joint + 1;
    }
    for (const QRectF& other : labels)
      if (&other != &label) {
        EXPECT_FALSE(other.intersects(label)) << where << ": two labels overlap";
      }
  }
}

TEST_F(CanvasLegendTest, JointRateLabelsNeverCoverALinkOrAJoint) {
  // Example 2.2 a: the arm stands still and every joint has a rate, whatever the posture.
  ASSERT_TRUE(document_.loadScenarioFile(":/scenarios/example-2.2a.json").isEmpty());
  ASSERT_EQ(document_.mode(), RunMode::Rates);
  const Eigen::VectorXd start = document_.posture();
  // Links leaving their joints up and to the right (where the labels used to sit), folded
  // back over each other, stretched out and hanging down.
  ASSERT_EQ(start.size(), 3);  // PRR
  const std::vector<Eigen::VectorXd> postures = {
      start,
      Eigen::Vector3d(0.3, 0.7, 0.6),
      Eigen::Vector3d(0.4, kPi / 4, 0.0),
      Eigen::Vector3d(0.2, 2.4, -2.2),
      Eigen::Vector3d(-0.2, 0.4, 0.9),
      Eigen::Vector3d(0.5, -0.5, 0.2),
  };
  for (bool presentation : {false, true}) {
    canvas_.setPresentation(presentation);
    for (std::size_t k = 0; k < postures.size(); ++k) {
      ASSERT_TRUE(document_.setPosture(postures[k]).isEmpty());
      canvas_.fitToScene();
      canvas_.repaint();
      expectLabelsClearOfTheArm(canvas_, document_, presentation,
                                "posture " + std::to_string(k) + (presentation ? ", F5" : ""));
    }
  }
  canvas_.setPresentation(false);
}

TEST(LabelPlacer, PlacesALabelClearOfASegmentThroughItsFirstChoice) {
  LabelPlacer placer(QRectF(0, 0, 400, 400));
  // A thick line straight through where the label would go first (right of the anchor).
  placer.avoidSegment(QPointF(200, 200), QPointF(390, 200), 5.0);
  placer.avoidDisc(QPointF(200, 200), 8.0);
  const QRectF box = placer.place(QPointF(200, 200), QSizeF(120, 18), 0.0, 6.0);
  EXPECT_GE(segmentRectDistance(QPointF(200, 200), QPointF(390, 200), box), 5.0);
  EXPECT_GE(pointRectDistance(QPointF(200, 200), box), 8.0);
  EXPECT_TRUE(QRectF(0, 0, 400, 400).contains(box));
  // A second label keeps off the first.
  const QRectF next = placer.place(QPointF(200, 200), QSizeF(120, 18), 0.0, 6.0);
  EXPECT_FALSE(next.intersects(box));
}

TEST(LabelPlacer, TheFreeSideOfAJointBisectsTheWidestAngle) {
  // Links to the right and up (pixel y down): the free side is down and left.
  const double angle = freeSideAngle({QPointF(1, 0), QPointF(0, -1)});
  EXPECT_NEAR(std::cos(angle), -std::sqrt(0.5), 1e-9);
  EXPECT_NEAR(std::sin(angle), std::sqrt(0.5), 1e-9);
}

TEST(LegendSettings, TheLegendIsRememberedBetweenRunsAndInTheViewMenu) {
  {
    MainWindow window;
    QAction* legend = nullptr;
    for (QAction* entry : window.menuBar()->actions())
      if (entry->text() == "&View" && entry->menu() != nullptr)
        for (QAction* action : entry->menu()->actions())
          if (action->menu() == window.canvas()->legendMenu())
            legend = action;
    ASSERT_NE(legend, nullptr) << "View > Legend";
    window.canvas()->setLegendVisible(false);
    window.canvas()->setLegendCorner(Qt::BottomLeftCorner);
    window.close();  // the settings are written when the window closes
  }
  {
    MainWindow next;
    EXPECT_FALSE(next.canvas()->legendVisible());
    EXPECT_EQ(next.canvas()->legendCorner(), Qt::BottomLeftCorner);
    // Leave the defaults for the tests after this one.
    next.canvas()->setLegendVisible(true);
    next.canvas()->setLegendCorner(Qt::TopRightCorner);
    next.close();
  }
  EXPECT_TRUE(QSettings().value("view/legend").toBool());
}

TEST(LegendKey, LShowsAndHidesTheLegend) {
  MainWindow window;
  window.show();
  QApplication::setActiveWindow(&window);
  ASSERT_TRUE(QTest::qWaitForWindowActive(&window));
  window.document().setRunning(false);
  ArmCanvas& canvas = *window.canvas();
  canvas.setFocus(Qt::OtherFocusReason);
  ASSERT_TRUE(canvas.legendVisible());
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_L);
  EXPECT_FALSE(canvas.legendVisible());
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_L);
  EXPECT_TRUE(canvas.legendVisible());
}

}  // namespace
}  // namespace redlab::gui
