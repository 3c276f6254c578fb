// With the Arm tab in front, a press on the end-effector grabs the target the arm has reached
// there, not the last link's length handle (which used to take the press and shorten the link
// to 0 as the target was dragged away); that handle stands off the tip along the link and
// still sets the length.
#include <gtest/gtest.h>

#include <QTest>

#include <cmath>
#include <vector>

#include "canvas/arm_canvas.h"
#include "canvas/path_handles.h"
#include "canvas_drag.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/session/arm_editing.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using test::dragOnWidget;
using test::WindowTest;

std::vector<double> linkLengths(const ArmModel& arm) {
  std::vector<double> lengths;
  for (const Joint& joint : arm.joints)
    lengths.push_back(joint.length);
  return lengths;
}

class TipPress : public WindowTest, public ::testing::WithParamInterface<const char*> {
 protected:
  // The preset's scene with the Arm tab in front and the target on the tip, as when the arm
  // has reached it.
  void SetUp() override {
    WindowTest::SetUp();
    for (const ArmPreset& preset : armPresets()) {
      if (preset.key == GetParam()) {
        ASSERT_TRUE(document().loadScenario(newScenario(preset)).isEmpty());
      }
    }
    ASSERT_EQ(document().model().name, GetParam());
    ASSERT_TRUE(document().setMode(RunMode::Live).isEmpty());
    document().setRunning(false);
    window_.showArmEditor();
    ASSERT_TRUE(window_.canvas()->armEditing());
    ASSERT_TRUE(document().setTarget(document().endEffector().head<2>()).isEmpty());
  }
  ArmCanvas& canvas() { return *window_.canvas(); }
  QPointF tip() { return canvas().view().toPixels(document().endEffector().head<2>()); }
};

TEST_P(TipPress, APressOnTheTipDragsTheTargetAndLeavesTheLinksAlone) {
  ASSERT_EQ(canvas().handleAt(tip()).kind, CanvasHandle::Kind::Target);
  const std::vector<double> lengths = linkLengths(document().model());
  const Eigen::Vector2d before = document().target().head<2>();
  const QPointF move(30.0, -20.0);
  dragOnWidget(canvas(), tip(), tip() + move);
  EXPECT_EQ(linkLengths(document().model()), lengths);
  // y is down on screen.
  const Eigen::Vector2d moved = document().target().head<2>() - before;
  EXPECT_NEAR(moved.x(), canvas().view().toWorld(move.x()), canvas().view().toWorld(1.5));
  EXPECT_NEAR(moved.y(), -canvas().view().toWorld(move.y()), canvas().view().toWorld(1.5));
}

TEST_P(TipPress, TheLastLinksLengthHandleStandsOffTheTipAndSetsTheLength) {
  const int last = document().model().dof() - 1;
  const QPointF handle =
      canvas().view().toPixels(LinkLengthHandle::position(document(), canvas().view(), last));
  // Beyond what a press on the target takes, and on the link's line past the tip.
  const QPointF off = handle - tip();
  EXPECT_NEAR(std::hypot(off.x(), off.y()), LinkLengthHandle::kTipClearance, 1.0);
  const double angle = linkAngle(document().model(), document().posture(), last);
  EXPECT_NEAR(off.x(), LinkLengthHandle::kTipClearance * std::cos(angle), 1.0);
  EXPECT_NEAR(off.y(), -LinkLengthHandle::kTipClearance * std::sin(angle), 1.0);
  ASSERT_EQ(canvas().handleAt(handle).kind, CanvasHandle::Kind::LinkLength);
  ASSERT_EQ(canvas().handleAt(handle).index, last);
  // A press on the handle without a move keeps the length; a drag 20 px outward adds 20 px.
  const Eigen::Vector2d target = document().target().head<2>();
  const double before = document().model().joints[last].length;
  const double pixel = canvas().view().toWorld(1.5);
  dragOnWidget(canvas(), handle, handle);
  EXPECT_NEAR(document().model().joints[last].length, before, pixel);
  const QPointF out(20.0 * std::cos(angle), -20.0 * std::sin(angle));
  dragOnWidget(canvas(), handle, handle + out);
  EXPECT_NEAR(document().model().joints[last].length, before + canvas().view().toWorld(20.0),
              pixel);
  EXPECT_EQ(document().target().head<2>(), target);
}

// The book's PRR arm and the 7R snake, whose q7 the press used to take.
INSTANTIATE_TEST_SUITE_P(Presets, TipPress, ::testing::Values("PRR", "7R"));

}  // namespace
}  // namespace redlab::gui
