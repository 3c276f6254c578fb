// The arm editor's preset box names the scene's arm (or "custom") through loads, edits and
// undo, and a joint turned between R and P takes the new type's limits with q_i clamped into
// them, said under the table, as one undo step.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>

#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/arm_editor_panel.h"
#include "redlab/session/arm_editing.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using test::WindowTest;

const ArmPreset& preset(const std::string& key) {
  for (const ArmPreset& p : armPresets())
    if (p.key == key)
      return p;
  throw std::invalid_argument("no preset " + key);
}

// The preset the box shows: its key, or "" for "custom".
QString shownPreset(const ArmEditorPanel& editor) {
  return editor.presetBox()->currentData().toString();
}

TEST_F(WindowTest, ThePresetBoxNamesTheScenesArmThroughLoadsEditsAndUndo) {
  ArmEditorPanel* editor = window_.armEditor();
  auto* use = editor->findChild<QPushButton*>("usePreset");
  ASSERT_TRUE(document().loadScenarioFile(":/scenarios/problem-2.1.json").isEmpty());
  EXPECT_EQ(shownPreset(*editor), "RRP");
  EXPECT_EQ(editor->presetBox()->currentText(), QString::fromStdString(preset("RRP").title));
  ASSERT_TRUE(document().loadScenarioFile(":/scenarios/example-2.7.json").isEmpty());
  EXPECT_EQ(shownPreset(*editor), "PRR") << "Example 2.1's arm, with Example 2.7's one limit";
  EXPECT_TRUE(use->isEnabled());

  // A longer link is no preset's arm.
  editor->table()->item(2, ArmEditorPanel::LengthColumn)->setText("0.8");
  ASSERT_EQ(editor->message(), "");
  EXPECT_EQ(shownPreset(*editor), "");
  EXPECT_EQ(editor->presetBox()->currentText(), "custom");
  EXPECT_FALSE(use->isEnabled()) << "custom is no preset to use";

  window_.undo().stack().undo();
  EXPECT_EQ(document().model().joints[2].length, 0.5);
  EXPECT_EQ(shownPreset(*editor), "PRR");
  window_.undo().stack().undo();
  EXPECT_EQ(shownPreset(*editor), "RRP") << "undoing the load brings back Problem 2.1's arm";

  // A preset picked but not used stays picked while the rest of the scene changes.
  editor->presetBox()->setCurrentIndex(editor->presetBox()->findData("7R"));
  ASSERT_TRUE(document().setTaskWeight(SceneTask::Orientation, 3.0).isEmpty());
  EXPECT_EQ(shownPreset(*editor), "7R");
  use->click();
  EXPECT_EQ(document().model().dof(), 7);
  EXPECT_EQ(shownPreset(*editor), "7R");
}

TEST_F(WindowTest, TurningAJointFromRToPResetsItsLimitsClampsQAndSaysSo) {
  ArmEditorPanel* editor = window_.armEditor();
  ASSERT_TRUE(document().loadScenario(newScenario(preset("3R"))).isEmpty());
  ASSERT_TRUE(document().setMode(RunMode::Live).isEmpty());
  document().setRunning(false);
  Eigen::VectorXd q = document().posture();
  q[1] = 1.5;  // rad: a P joint's default range ends well before 1.5 m
  ASSERT_TRUE(document().setPosture(q).isEmpty());
  const ArmModel before = document().model();
  const int steps = window_.undo().stack().count();

  auto* type = qobject_cast<QComboBox*>(editor->table()->cellWidget(1, ArmEditorPanel::TypeColumn));
  ASSERT_NE(type, nullptr);
  type->setCurrentIndex(type->findText("P"));
  EXPECT_EQ(editor->message(), "");
  const Joint& joint = document().model().joints[1];
  EXPECT_EQ(joint.type, JointType::Prismatic);
  const JointLimits defaults = defaultJointLimits(JointType::Prismatic);
  ASSERT_TRUE(joint.limits.has_value());
  EXPECT_EQ(joint.limits->lower, defaults.lower);
  EXPECT_EQ(joint.limits->upper, defaults.upper);
  EXPECT_EQ(document().posture()[1], defaults.upper) << "q2 clamped into the new range";
  EXPECT_GE(document().scenario().plan.initialPosture[1], defaults.lower);
  EXPECT_LE(document().scenario().plan.initialPosture[1], defaults.upper);
  // The table shows the new limits, and the note says what happened.
  EXPECT_EQ(editor->table()->item(1, ArmEditorPanel::UpperColumn)->text().toDouble(),
            defaults.upper);
  EXPECT_TRUE(editor->note().contains("q2 is now P")) << editor->note().toStdString();
  EXPECT_TRUE(editor->note().contains("clamped")) << editor->note().toStdString();
  EXPECT_EQ(window_.undo().stack().count(), steps + 1);
  // Undo brings back the R joint, its limits and q2, and the note, which spoke of the change,
  // is gone.
  window_.undo().stack().undo();
  EXPECT_EQ(document().model().joints[1].type, JointType::Revolute);
  EXPECT_EQ(document().model().joints[1].limits->upper, before.joints[1].limits->upper);
  EXPECT_EQ(document().posture()[1], 1.5);
  EXPECT_EQ(type->currentText(), "R");
  EXPECT_EQ(editor->note(), "");
}

}  // namespace
}  // namespace redlab::gui
