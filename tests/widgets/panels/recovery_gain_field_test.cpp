// The joint-limit task's recovery gain k_q in the Solver panel, beside the obstacle task's
// push-out gain k_r: each field shows its own task's value with its unit, and what is typed in
// one changes that task only, through the window's wiring.
#include <gtest/gtest.h>

#include <QTest>

#include "controls/number_field.h"
#include "panels/solver_panel.h"
#include "redlab/methods/task_description.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

using test::WindowTest;

const TaskParameter& limitRecovery() {
  return taskParameter(TaskType::JointLimits, TaskField::RecoveryGain);
}

// Types `entry` into `field` and presses Enter, as a user does.
void typeInto(NumberField* field, const QString& entry) {
  field->setFocus();
  field->selectAll();
  QTest::keyClicks(field, entry);
  QTest::keyClick(field, Qt::Key_Return);
}

TEST(RecoveryGainField, ShowsTheScenesGainWithItsUnitAndZeroForTheBooksExample) {
  SceneDocument document;
  SolverPanel panel(document);
  NumberField* kq = panel.recoveryGainField(SceneTask::JointLimits);
  ASSERT_NE(kq, nullptr);
  EXPECT_EQ(panel.recoveryGainField(SceneTask::Orientation), nullptr);
  EXPECT_NE(kq, panel.recoveryGainField(SceneTask::Obstacles));
  ASSERT_TRUE(document.loadScenarioFile(":/scenarios/example-2.7.json").isEmpty());
  EXPECT_EQ(document.recoveryGain(SceneTask::JointLimits), 0.0) << "z-dot^d = 0 (Eq. 2.77)";
  EXPECT_EQ(kq->value(), document.recoveryGain(SceneTask::JointLimits));
  EXPECT_TRUE(kq->text().endsWith(QString::fromUtf8(limitRecovery().unit)))
      << kq->text().toStdString();
  EXPECT_TRUE(kq->isEnabled());
  // The field is named as the catalogue names it, and the null-space method, which avoids the
  // limits by the cost of Eq. 2.88 instead, greys it out.
  EXPECT_EQ(kq->name(), QString::fromUtf8(limitRecovery().formLabel));
  ASSERT_TRUE(document.setMethod(Method::NullSpace).isEmpty());
  EXPECT_FALSE(kq->isEnabled());
}

class RecoveryGainWindow : public WindowTest {};

TEST_F(RecoveryGainWindow, TypingKqChangesTheJointLimitTaskOnly) {
  ASSERT_TRUE(document().loadScenarioFile(":/scenarios/example-2.9.json").isEmpty());
  for (SceneTask task : {SceneTask::JointLimits, SceneTask::Obstacles})
    ASSERT_TRUE(document().setTaskEnabled(task, true).isEmpty());
  SolverPanel* panel = window_.solverPanel();
  const double before = document().recoveryGain(SceneTask::JointLimits);
  const double pushOut = document().recoveryGain(SceneTask::Obstacles);
  const double typed = before + 1.5;
  typeInto(panel->recoveryGainField(SceneTask::JointLimits), QString::number(typed));
  EXPECT_EQ(document().recoveryGain(SceneTask::JointLimits), typed);
  EXPECT_EQ(document().recoveryGain(SceneTask::Obstacles), pushOut);
  EXPECT_TRUE(panel->message().isEmpty()) << panel->message().toStdString();
  // The push-out field changes the obstacle task only.
  typeInto(panel->recoveryGainField(SceneTask::Obstacles), QString::number(pushOut + 0.5));
  EXPECT_EQ(document().recoveryGain(SceneTask::Obstacles), pushOut + 0.5);
  EXPECT_EQ(document().recoveryGain(SceneTask::JointLimits), typed);
}

TEST_F(RecoveryGainWindow, ANegativeKqIsRefusedInlineAndTheSceneKeepsItsGain) {
  ASSERT_TRUE(document().loadScenarioFile(":/scenarios/example-2.7.json").isEmpty());
  SolverPanel* panel = window_.solverPanel();
  NumberField* kq = panel->recoveryGainField(SceneTask::JointLimits);
  const double before = document().recoveryGain(SceneTask::JointLimits);
  typeInto(kq, "-1");
  EXPECT_EQ(document().recoveryGain(SceneTask::JointLimits), before);
  EXPECT_TRUE(kq->showsRefusedEntry());
  EXPECT_TRUE(panel->message().contains(QString::fromUtf8(limitRecovery().formLabel)))
      << panel->message().toStdString();
}

}  // namespace
}  // namespace redlab::gui
