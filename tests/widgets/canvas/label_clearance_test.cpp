// What the canvas draws stays readable: an obstacle's name is never under a marker, a
// joint-rate label never over an obstacle's body, and a 32-joint arm's joint circles leave its
// links visible.
#include <gtest/gtest.h>

#include <QTest>

#include <cmath>
#include <string>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_style.h"
#include "canvas/joint_size.h"
#include "canvas/label_placement.h"
#include "document/scene_document.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/scenario/scenario.h"

namespace redlab::gui {
namespace {

class LabelClearanceTest : public ::testing::Test {
 protected:
  void SetUp() override {
    document_.setRunning(false);
    canvas_.resize(900, 600);
    canvas_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&canvas_));
  }

  SceneDocument document_;
  ArmCanvas canvas_{document_};
};

TEST_F(LabelClearanceTest, AnObstaclesNameIsNeverUnderTheTarget) {
  ASSERT_FALSE(document_.obstacles().empty());
  // The live target dragged onto each obstacle's centre in turn, where its name used to be.
  for (std::size_t i = 0; i < document_.obstacles().size(); ++i) {
    ASSERT_TRUE(document_.setTarget(document_.obstacles()[i].centre).isEmpty());
    canvas_.repaint();
    const std::vector<QRectF>& names = canvas_.obstacleLabelRects();
    ASSERT_EQ(names.size(), document_.obstacles().size());
    // drawTarget(): a ring of 12 px with ticks to 18 px.
    EXPECT_GT(pointRectDistance(canvas_.targetPixel(), names[i]), 18.0)
        << "O" << i + 1 << " under the target";
  }
}

TEST_F(LabelClearanceTest, JointRateLabelsAreNeverOverAnObstacle) {
  ASSERT_TRUE(document_.loadScenarioFile(":/scenarios/example-2.2a.json").isEmpty());
  ASSERT_EQ(document_.mode(), RunMode::Rates);
  canvas_.fitToScene();
  canvas_.repaint();
  const std::vector<QRectF> before = canvas_.jointLabelRects();
  ASSERT_FALSE(before.empty());
  // An obstacle put where each label was: the label must move off its body.
  for (std::size_t k = 0; k < before.size(); ++k) {
    SCOPED_TRACE("label " + std::to_string(k));
    while (!document_.obstacles().empty())
      ASSERT_TRUE(document_.removeObstacle(0).isEmpty());
    const Eigen::Vector2d centre = canvas_.view().toWorld(before[k].center());
    ASSERT_TRUE(document_.addObstacle(centre, 0.08).isEmpty());
    canvas_.repaint();
    const Obstacle& obstacle = document_.obstacles().front();
    const QPointF body = canvas_.view().toPixels(obstacle.centre);
    const double radius = canvas_.view().toPixels(obstacle.effectiveBodyRadius());
    ASSERT_FALSE(canvas_.jointLabelRects().empty());
    for (const QRectF& label : canvas_.jointLabelRects())
      EXPECT_GE(pointRectDistance(body, label), radius) << "a rate label over the obstacle";
  }
}

TEST_F(LabelClearanceTest, ThirtyTwoJointCirclesLeaveTheLinksVisible) {
  ArmModel arm;
  for (int i = 0; i < kMaxArmJoints; ++i)
    arm.joints.push_back(Joint{JointType::Revolute, 0.05, std::nullopt});
  ASSERT_TRUE(document_.setArm(arm).isEmpty());
  canvas_.fitToScene();
  canvas_.repaint();
  const double preferred = style::sizes(false).joint;
  const double radius =
      jointRadius(preferred, document_.model(), document_.posture(), canvas_.view());
  EXPECT_LT(radius, preferred);
  EXPECT_GE(radius, kMinJointRadius);
  // The two circles at a link's ends cover at most half of it.
  for (int link = 0; link < document_.model().dof(); ++link) {
    const QPointF a = canvas_.jointPixel(link);
    const QPointF b = canvas_.jointPixel(link + 1);
    const double length = std::hypot(b.x() - a.x(), b.y() - a.y());
    if (4.0 * kMinJointRadius <= length) {
      EXPECT_LE(2.0 * radius, 0.5 * length + 1e-9) << "link " << link + 1;
    }
  }
  // Three long links keep the style's circles.
  ArmModel three;
  for (int i = 0; i < 3; ++i)
    three.joints.push_back(Joint{JointType::Revolute, 0.5, std::nullopt});
  ASSERT_TRUE(document_.setArm(three).isEmpty());
  canvas_.fitToScene();
  EXPECT_EQ(jointRadius(preferred, document_.model(), document_.posture(), canvas_.view()),
            preferred);
}

}  // namespace
}  // namespace redlab::gui
