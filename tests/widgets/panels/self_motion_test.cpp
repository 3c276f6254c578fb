// The self-motion explorer: its slider moves the arm without moving the end-effector.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QSlider>
#include <QStyle>
#include <QStyleOptionSlider>
#include <QTabWidget>
#include <QTest>
#include <QUndoStack>

#include "canvas_drag.h"
#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/example_browser.h"
#include "panels/self_motion_panel.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/costs.h"
#include "window_fixture.h"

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

// The side panel's tab that holds `page`, brought to the front as a click on its tab would.
void showTab(QWidget& page) {
  for (QWidget* parent = page.parentWidget(); parent != nullptr; parent = parent->parentWidget())
    if (auto* tabs = qobject_cast<QTabWidget*>(parent)) {
      tabs->setCurrentWidget(&page);
      return;
    }
  FAIL() << "the panel is not in a tab widget";
}

// Where a slider draws its handle, as QSlider::initStyleOption() describes it to the style.
QPoint handleCentre(const QSlider& slider) {
  QStyleOptionSlider option;
  option.initFrom(&slider);
  option.subControls = QStyle::SC_None;
  option.activeSubControls = QStyle::SC_None;
  option.orientation = slider.orientation();
  option.minimum = slider.minimum();
  option.maximum = slider.maximum();
  option.sliderPosition = slider.sliderPosition();
  option.sliderValue = slider.value();
  option.singleStep = slider.singleStep();
  option.pageStep = slider.pageStep();
  option.tickPosition = slider.tickPosition();
  option.tickInterval = slider.tickInterval();
  option.upsideDown = slider.invertedAppearance() != (option.direction == Qt::RightToLeft);
  option.state |= QStyle::State_Horizontal;
  return slider.style()
      ->subControlRect(QStyle::CC_Slider, &option, QStyle::SC_SliderHandle, &slider)
      .center();
}

// The panel as the window holds it, behind another tab.
class SelfMotionInTheWindow : public test::WindowTest {
 protected:
  SelfMotionPanel& panel() { return *window_.selfMotionPanel(); }
};

TEST_F(SelfMotionInTheWindow, AProblemOpenedWhileHiddenIsTracedWhenThePanelIsShown) {
  // A fresh start with problem-2.7: the RRP arm replaces the default PRR arm while the
  // Self-motion tab is behind the Solver tab.
  ASSERT_FALSE(panel().isVisible());
  ASSERT_TRUE(window_.openScenario(":/scenarios/problem-2.7.json").isEmpty());
  document().setRunning(false);
  showTab(panel());
  ASSERT_TRUE(panel().isVisible());
  const SelfMotionPath& path = panel().path();
  ASSERT_GT(path.size(), 10);
  EXPECT_LT((path.postures.col(path.origin) - document().posture()).norm(), 1e-12)
      << "the trace runs through the RRP arm's posture, not the PRR arm's";
  const Eigen::Vector2d tip = document().endEffector().head<2>();
  EXPECT_LT((panel().tracedTip() - tip).norm(), 1e-12);
  const Eigen::VectorXd start = document().posture();
  QSlider* slider = panel().slider();
  for (int value :
       {slider->minimum(), slider->maximum(), (slider->minimum() + slider->maximum()) / 3}) {
    slider->setValue(value);
    EXPECT_LT((document().endEffector().head<2>() - tip).norm(), SelfMotionPanel::kTipTolerance)
        << "slider at " << value;
  }
  EXPECT_GT((document().posture() - start).norm(), 0.05) << "the arm did move";
}

TEST_F(SelfMotionInTheWindow, ASceneChangedWhileHiddenIsNeverAppliedFromTheOldTrace) {
  showTab(panel());
  ASSERT_GT(panel().path().size(), 10);
  // The trace of the default arm is on the panel; the scene changes behind another tab.
  showTab(*window_.exampleBrowser());
  ASSERT_TRUE(window_.openScenario(":/scenarios/problem-2.7.json").isEmpty());
  document().setRunning(false);
  const Eigen::Vector2d tip = document().endEffector().head<2>();
  // Even driven while hidden, the slider only asks for postures that keep this tip.
  QSlider* slider = panel().slider();
  slider->setValue(slider->minimum());
  slider->setValue(slider->maximum());
  EXPECT_LT((document().endEffector().head<2>() - tip).norm(), SelfMotionPanel::kTipTolerance);
}

TEST_F(SelfMotionInTheWindow, ASliderDragIsOneUndoStep) {
  showTab(panel());
  QSlider* slider = panel().slider();
  ASSERT_GT(slider->maximum() - slider->minimum(), 50);
  QApplication::processEvents();  // lay the slider out before reading its handle's place
  const Eigen::VectorXd start = document().posture();
  const Eigen::Vector2d tip = document().endEffector().head<2>();
  QUndoStack& stack = window_.undo().stack();
  const int steps = stack.count();
  const int valueBefore = slider->value();
  const QPoint from = handleCentre(*slider);
  test::dragOnWidget(*slider, from, from + QPoint(slider->width() / 4, 0));
  ASSERT_GT(slider->value() - valueBefore, 8) << "the drag moved the slider over many samples";
  EXPECT_GT((document().posture() - start).norm(), 0.05);
  EXPECT_LT((document().endEffector().head<2>() - tip).norm(), SelfMotionPanel::kTipTolerance);
  EXPECT_EQ(stack.count(), steps + 1) << "one press, eight moves and a release: one undo step";
  stack.undo();
  EXPECT_LT((document().posture() - start).norm(), 1e-12);
}

}  // namespace
}  // namespace redlab::gui
