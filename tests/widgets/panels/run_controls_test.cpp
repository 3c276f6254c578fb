// The plan fields and the solver panel's number fields tell the truth:
// what they show is in effect, an entry outside the scenario format's range is refused in red
// and named instead of clamped or dropped, and an edit re-plans by itself. In live mode the
// controls that do nothing there rest (item 14).
#include <gtest/gtest.h>

#include <QComboBox>
#include <QFile>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

#include "controls/number_field.h"
#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "panels/run_controls.h"
#include "panels/solver_panel.h"
#include "redlab/scenario/scenario.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

class RunControlsTest : public test::WindowTest {
 protected:
  RunControls& controls() { return *window_.runControls(); }
  // Types `text` into `field` and presses Enter, as a user would.
  static void type(NumberField* field, const QString& text) {
    field->setFocus();
    field->selectAll();
    QTest::keyClicks(field, text);
    QTest::keyClick(field, Qt::Key_Return);
  }
  void planDefaultScene() {
    QTest::mouseClick(controls().planButton(), Qt::LeftButton);
    ASSERT_EQ(document().mode(), RunMode::Trajectory);
    ASSERT_EQ(document().trajectory()->size(), 1001);
    document().setRunning(false);
  }
};

TEST_F(RunControlsTest, EntriesOutsideTheFormatsRangeAreRefusedInRedAndThePlanStays) {
  planDefaultScene();
  const TrajectoryPlan before = document().scenario().plan;
  struct Entry {
    NumberField* field;
    QString text;
    QString range;  // what the message must say is allowed
  };
  const std::vector<Entry> entries = {
      {controls().intervalsField(), "0", "a whole number from 1 to 10000000"},
      {controls().intervalsField(), "2.5", "a whole number from 1 to 10000000"},
      {controls().intervalsField(), "10000001", "a whole number from 1 to 10000000"},
      {controls().intervalsField(), "many", "a whole number from 1 to 10000000"},
      {controls().decelerationField(), "0", "α must be a number > 0"},
      {controls().periodField(), "0", "T must be a number ≥ 1e-06 s"},
  };
  for (const Entry& entry : entries) {
    SCOPED_TRACE(entry.text.toStdString());
    type(entry.field, entry.text);
    EXPECT_TRUE(entry.field->showsRefusedEntry());
    EXPECT_NE(entry.field->text(), QString()) << "the entry stays where it was typed";
    EXPECT_TRUE(controls().message().contains(entry.field->name()))
        << controls().message().toStdString();
    EXPECT_TRUE(controls().message().contains(entry.range)) << controls().message().toStdString();
    const TrajectoryPlan& plan = document().scenario().plan;
    EXPECT_EQ(plan.intervals, before.intervals);
    EXPECT_EQ(plan.period, before.period);
    EXPECT_EQ(plan.deceleration, before.deceleration);
    EXPECT_EQ(entry.field->value(), entry.field == controls().intervalsField() ? before.intervals
                                    : entry.field == controls().decelerationField()
                                        ? before.deceleration
                                        : before.period);
    EXPECT_FALSE(controls().planIsStale());
  }
  // A valid entry is taken and clears the red line and the red frames.
  type(controls().intervalsField(), "1 000");  // not a number either
  EXPECT_TRUE(controls().intervalsField()->showsRefusedEntry());
  type(controls().intervalsField(), "500");
  EXPECT_EQ(document().scenario().plan.intervals, 500);
  EXPECT_TRUE(controls().message().isEmpty()) << controls().message().toStdString();
  for (NumberField* field :
       {controls().periodField(), controls().intervalsField(), controls().decelerationField()})
    EXPECT_FALSE(field->showsRefusedEntry()) << field->name().toStdString();
}

TEST_F(RunControlsTest, SolverFieldsAcceptWhatTheFileAcceptsAndRefuseTheRestInRed) {
  SolverPanel& panel = *window_.solverPanel();
  ASSERT_TRUE(document().setMethod(Method::DampedLeastSquares).isEmpty());
  NumberField* lambda = panel.lambdaField();
  // A file may say lambda = 100; the field used to clamp it to 10.
  type(lambda, "100");
  EXPECT_EQ(document().settings().lambda, 100.0);
  EXPECT_EQ(lambda->value(), 100.0);
  EXPECT_EQ(lambda->text(), "100");
  EXPECT_TRUE(panel.message().isEmpty()) << panel.message().toStdString();
  type(lambda, "-0.5");
  EXPECT_EQ(document().settings().lambda, 100.0);
  EXPECT_TRUE(lambda->showsRefusedEntry());
  EXPECT_EQ(lambda->text(), "-0.5");
  EXPECT_TRUE(panel.message().contains("λ")) << panel.message().toStdString();
  EXPECT_TRUE(panel.message().contains("≥ 0")) << panel.message().toStdString();
  // A redraw of the panel (another edit elsewhere) keeps the refused entry on screen.
  ASSERT_TRUE(document().setTaskWeight(SceneTask::Obstacles, 500.0).isEmpty());
  EXPECT_EQ(lambda->text(), "-0.5");
  // Escape brings back the value in effect.
  lambda->setFocus();
  QTest::keyClick(lambda, Qt::Key_Escape);
  EXPECT_EQ(lambda->text(), "100");
  EXPECT_FALSE(lambda->showsRefusedEntry());
  // Up steps from the value in effect; at the range's end Down stops instead of going past.
  type(lambda, "0.01");
  ASSERT_EQ(document().settings().lambda, 0.01);
  QTest::keyClick(lambda, Qt::Key_Down);
  EXPECT_EQ(document().settings().lambda, 0.0);
  QTest::keyClick(lambda, Qt::Key_Down);
  EXPECT_EQ(document().settings().lambda, 0.0);
  EXPECT_FALSE(lambda->showsRefusedEntry());
}

TEST_F(RunControlsTest, AnEditRePlansOnceAfterAPauseAndTheFieldsShowThePlanInEffect) {
  planDefaultScene();
  QSignalSpy runs(&document(), &SceneDocument::trajectoryChanged);
  NumberField* intervals = controls().intervalsField();
  // A burst of edits: each is in effect at once, the run on screen is marked stale ...
  type(intervals, "300");
  type(intervals, "200");
  EXPECT_EQ(document().scenario().plan.intervals, 200);
  EXPECT_EQ(intervals->value(), 200);
  EXPECT_TRUE(controls().planIsStale());
  EXPECT_NE(controls().planButton()->styleSheet(), QString()) << "the Plan button says so";
  EXPECT_EQ(document().trajectory()->size(), 1001);
  // ... and one re-plan follows the last of them.
  QTest::qWait(RunControls::kReplanDelayMs + 200);
  EXPECT_EQ(runs.count(), 1);
  ASSERT_TRUE(document().trajectory().has_value());
  EXPECT_EQ(document().trajectory()->size(), 201);
  EXPECT_FALSE(controls().planIsStale());
  EXPECT_EQ(controls().planButton()->styleSheet(), QString());
  EXPECT_EQ(intervals->text(), "200");
  // The integrator re-plans as well.
  QComboBox* integrator = controls().integratorBox();
  const int rk4 = integrator->findData(static_cast<int>(Integrator::RungeKutta4));
  integrator->setCurrentIndex(rk4);
  emit integrator->activated(rk4);
  EXPECT_TRUE(controls().planIsStale());
  QTest::qWait(RunControls::kReplanDelayMs + 200);
  EXPECT_EQ(runs.count(), 2);
  EXPECT_FALSE(controls().planIsStale());
}

TEST_F(RunControlsTest, ALongRunWaitsForPlanInsteadOfHoldingTheWindow) {
  planDefaultScene();
  QSignalSpy runs(&document(), &SceneDocument::trajectoryChanged);
  type(controls().intervalsField(), QString::number(kMaxAutoReplanIntervals + 1));
  EXPECT_EQ(document().scenario().plan.intervals, kMaxAutoReplanIntervals + 1);
  EXPECT_TRUE(controls().planIsStale());
  EXPECT_FALSE(controls().replansByItself());
  QTest::qWait(RunControls::kReplanDelayMs + 200);
  EXPECT_EQ(runs.count(), 0) << "no run of 10^5 + 1 steps started by a keystroke";
  // The button says which click it waits for, in the status line's words.
  const QString waits =
      QString::fromStdString(LabSession::waitsForPlan(kMaxAutoReplanIntervals + 1));
  EXPECT_TRUE(controls().planButton()->toolTip().contains(waits))
      << controls().planButton()->toolTip().toStdString();
  // Back under the bound, the edit re-plans by itself again.
  type(controls().intervalsField(), "500");
  EXPECT_TRUE(controls().replansByItself());
}

TEST_F(RunControlsTest, TheFieldsAndTheFileAgreeOnTheLargestN) {
  QTemporaryDir dir;
  ASSERT_TRUE(dir.isValid());
  QFile shipped(":/scenarios/example-2.6.json");
  ASSERT_TRUE(shipped.open(QIODevice::ReadOnly));
  const QString text = QString::fromUtf8(shipped.readAll());
  ASSERT_TRUE(text.contains("\"intervals\": 1000")) << text.toStdString();
  const auto withIntervals = [&](long long n) {
    const QString path = dir.filePath(QString("n%1.json").arg(n));
    QFile file(path);
    EXPECT_TRUE(file.open(QIODevice::WriteOnly));
    file.write(
        QString(text).replace("\"intervals\": 1000", QString("\"intervals\": %1").arg(n)).toUtf8());
    return path;
  };
  // The largest N a file may say opens, and the field shows that N, not a clamped one.
  ASSERT_TRUE(window_.openScenario(withIntervals(kMaxPlanIntervals)).isEmpty())
      << document().statusMessage().toStdString();
  EXPECT_EQ(document().scenario().plan.intervals, kMaxPlanIntervals);
  EXPECT_EQ(controls().intervalsField()->text(), QString::number(kMaxPlanIntervals));
  // One more is refused by the file and by the field alike, with the same range.
  const QString problem = window_.openScenario(withIntervals(kMaxPlanIntervals + 1));
  EXPECT_TRUE(problem.contains("trajectory.intervals")) << problem.toStdString();
  EXPECT_TRUE(problem.contains("from 1 to 10000000")) << problem.toStdString();
  EXPECT_EQ(document().scenario().plan.intervals, kMaxPlanIntervals) << "the scene stays";
  EXPECT_FALSE(document().setPlan(10.0, kMaxPlanIntervals + 1, 2.0, Integrator::Euler).isEmpty());
  EXPECT_TRUE(controls().intervalsField()->rangeMessage().contains("from 1 to 10000000"));
}

// Item 14: in live mode T, N, alpha, the integrator and the timeline do nothing and rest;
// Plan stays, as the way to a planned run.
TEST_F(RunControlsTest, LiveModeRestsWhatOnlyTrajectoryModeReads) {
  ASSERT_EQ(document().mode(), RunMode::Live);
  const std::vector<QWidget*> planOnly = {controls().periodField(), controls().intervalsField(),
                                          controls().decelerationField(),
                                          controls().integratorBox(), controls().timeline()};
  for (QWidget* widget : planOnly)
    EXPECT_FALSE(widget->isEnabled()) << widget->metaObject()->className();
  EXPECT_TRUE(controls().planButton()->isEnabled());
  planDefaultScene();
  for (QWidget* widget : planOnly)
    EXPECT_TRUE(widget->isEnabled()) << widget->metaObject()->className();
  ASSERT_TRUE(document().setMode(RunMode::Live).isEmpty());
  for (QWidget* widget : planOnly)
    EXPECT_FALSE(widget->isEnabled()) << widget->metaObject()->className();
}

}  // namespace
}  // namespace redlab::gui
