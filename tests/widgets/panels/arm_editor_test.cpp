// The arm editor: the table edits the arm as one undo step each, refuses what the core refuses
// with the reason under it, adds, removes and moves joints, and File > New starts a scene on a
// preset that saves and reads back.
#include <gtest/gtest.h>

#include <QAction>
#include <QComboBox>
#include <QPushButton>
#include <QTableWidget>
#include <QUndoStack>

#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/arm_editor_panel.h"
#include "redlab/math_constants.h"
#include "redlab/scenario/scenario.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using test::WindowTest;

QPushButton* button(const QWidget& panel, const char* name) {
  return panel.findChild<QPushButton*>(name);
}

void typeInto(QTableWidget* table, int row, int column, const QString& text) {
  table->item(row, column)->setText(text);
}

TEST_F(WindowTest, ArmTableEditsAreOneUndoStepEachAndRefusalsStayInTheTable) {
  ArmEditorPanel* editor = window_.armEditor();
  ASSERT_NE(editor, nullptr);
  QTableWidget* table = editor->table();
  ASSERT_EQ(table->rowCount(), 3);
  const int steps = window_.undo().stack().count();

  typeInto(table, 2, ArmEditorPanel::LengthColumn, "0.75");
  EXPECT_EQ(editor->message(), "");
  EXPECT_DOUBLE_EQ(document().model().joints[2].length, 0.75);
  EXPECT_EQ(window_.undo().stack().count(), steps + 1);

  // Lower above upper: the core's message, the cell stays as typed, the arm as it was.
  typeInto(table, 1, ArmEditorPanel::LowerColumn, "3");
  EXPECT_NE(editor->message().indexOf("joint 2"), -1) << editor->message().toStdString();
  EXPECT_EQ(table->item(1, ArmEditorPanel::LowerColumn)->text(), "3");
  EXPECT_LT(document().model().joints[1].limits->lower, 0.0);
  EXPECT_EQ(window_.undo().stack().count(), steps + 1);

  // Not a number.
  typeInto(table, 1, ArmEditorPanel::LowerColumn, "abc");
  EXPECT_NE(editor->message().indexOf("'abc' is not a number (write e.g. 0.25"), -1)
      << editor->message().toStdString();

  // A limit as the book writes it, read as every number field reads it.
  typeInto(table, 1, ArmEditorPanel::LowerColumn, "-pi/4");
  EXPECT_EQ(editor->message(), "");
  EXPECT_DOUBLE_EQ(document().model().joints[1].limits->lower, -kPi / 4);

  // Emptying both limits removes them: one more step, and the message is gone.
  typeInto(table, 1, ArmEditorPanel::LowerColumn, "");
  typeInto(table, 1, ArmEditorPanel::UpperColumn, "");
  EXPECT_EQ(editor->message(), "");
  EXPECT_FALSE(document().model().joints[1].limits.has_value());

  window_.undo().stack().undo();
  EXPECT_TRUE(document().model().joints[1].limits.has_value());
  EXPECT_EQ(table->item(1, ArmEditorPanel::UpperColumn)->text().isEmpty(), false)
      << "the table shows the arm undo brought back";
}

TEST_F(WindowTest, ArmEditorAddsRemovesAndMovesJoints) {
  ArmEditorPanel* editor = window_.armEditor();
  QTableWidget* table = editor->table();
  table->selectRow(0);
  button(*editor, "addJoint")->click();
  ASSERT_EQ(document().model().dof(), 4);
  EXPECT_EQ(document().posture().size(), 4);
  EXPECT_EQ(table->rowCount(), 4);
  EXPECT_EQ(document().model().joints[1].type, JointType::Revolute) << "added after row 1";
  EXPECT_EQ(document().model().joints[0].type, JointType::Prismatic);

  table->selectRow(0);
  button(*editor, "jointDown")->click();
  EXPECT_EQ(document().model().joints[1].type, JointType::Prismatic);
  EXPECT_EQ(document().model().joints[0].type, JointType::Revolute);

  table->selectRow(1);
  button(*editor, "removeJoint")->click();
  EXPECT_EQ(document().model().dof(), 3);
  for (const Joint& joint : document().model().joints)
    EXPECT_EQ(joint.type, JointType::Revolute);

  // A frame of the live loop runs on the new arm.
  document().step();
  EXPECT_TRUE(document().posture().allFinite());

  // A preset replaces the arm only.
  auto* presets = editor->findChild<QComboBox*>("armPresets");
  presets->setCurrentIndex(presets->findData("7R"));
  button(*editor, "usePreset")->click();
  EXPECT_EQ(document().model().dof(), 7);
  EXPECT_EQ(table->rowCount(), 7);
}

TEST_F(WindowTest, FileNewStartsASceneOnAPresetThatSavesAndReadsBack) {
  QAction* snake = window_.findChild<QAction*>("new-7R");
  ASSERT_NE(snake, nullptr);
  snake->trigger();
  EXPECT_EQ(document().model().dof(), 7);
  EXPECT_TRUE(document().obstacles().empty());
  EXPECT_TRUE(window_.currentFile().isEmpty());
  const Scenario reread = parseScenario(toJson(document().scenario()), "<saved>");
  EXPECT_TRUE(sameScenario(reread, document().scenario()));
  EXPECT_EQ(document().planTrajectory(), "");
  EXPECT_TRUE(document().session().trajectory().has_value());
  EXPECT_TRUE(document().session().trajectory()->reachedTarget);
  window_.undo().stack().undo();
  EXPECT_EQ(document().model().dof(), 3) << "New is one undo step";
}

}  // namespace
}  // namespace redlab::gui
