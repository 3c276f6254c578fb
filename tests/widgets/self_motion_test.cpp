// The self-motion explorer: its slider moves the arm without moving the end-effector.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QSlider>

#include "redlab/costs.h"
#include "redlab/kinematics.h"
#include "scenario_library.h"
#include "scene_document.h"
#include "self_motion_panel.h"

namespace redlab::gui {
namespace {

TEST(SelfMotionExplorer, SliderKeepsTheEndEffectorWithinAMicrometre) {
  SceneDocument document;
  document.setRunning(false);
  ASSERT_TRUE(document.loadScenario(readScenario(":/scenarios/example-2.2a.json")).isEmpty());
  SelfMotionPanel panel(document);
  QObject::connect(&panel, &SelfMotionPanel::postureRequested, &document,
                   [&document](const Eigen::VectorXd& q) { document.setPosture(q); });
  const Eigen::Vector2d tip = document.endEffector().head<2>();
  const Eigen::VectorXd start = document.posture();
  ASSERT_GT(panel.path().size(), 10);
  for (int value : {panel.slider()->minimum(), panel.slider()->maximum(),
                    (panel.slider()->minimum() + panel.slider()->maximum()) / 3}) {
    panel.slider()->setValue(value);
    EXPECT_LT((document.endEffector().head<2>() - tip).norm(), 1e-6);
  }
  EXPECT_GT((document.posture() - start).norm(), 0.05) << "the arm did move";
}

TEST(SelfMotionExplorer, MarksWhereGradientProjectionSettles) {
  SceneDocument document;  // the default scene has limits on every joint
  document.setRunning(false);
  SelfMotionPanel panel(document);
  const int settle = panel.settlingSample();
  ASSERT_GE(settle, 0);
  ASSERT_LT(settle, panel.path().size());
  // Joint-range cost: no neighbour of the settling point is lower.
  panel.measureBox()->setCurrentIndex(0);
  const ArmModel& model = document.model();
  JointRangeWeights weights;
  weights.centre = Eigen::VectorXd::Zero(3);
  weights.range = Eigen::VectorXd::Zero(3);
  for (int i = 0; i < 3; ++i) {
    weights.centre[i] = model.joints[i].limits->centre();
    weights.range[i] = model.joints[i].limits->range();
  }
  const PNormJointRangeCost cost(weights, 6.0);
  const double atSettle = cost.value(panel.path().postures.col(settle));
  if (settle > 0) {
    EXPECT_LE(atSettle, cost.value(panel.path().postures.col(settle - 1)));
  }
  if (settle + 1 < panel.path().size()) {
    EXPECT_LE(atSettle, cost.value(panel.path().postures.col(settle + 1)));
  }
  EXPECT_LE(atSettle, cost.value(panel.path().postures.col(panel.path().origin)));
}

}  // namespace
}  // namespace redlab::gui
