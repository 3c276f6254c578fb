// Saving a changed example: the file gets a name of its own, a "based on" title, an arm named
// for what it is and the example's lesson; the live loop's K and speed, set in the Solver
// panel, are undoable edits that the file keeps in its live section.
#include <gtest/gtest.h>

#include <QApplication>
#include <QFileInfo>
#include <QMessageBox>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

#include "controls/number_field.h"
#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/solver_panel.h"
#include "redlab/scenario/scenario_copy.h"

namespace redlab::gui {
namespace example_copy_test {

class ExampleCopyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(files_.isValid());
    window_ = std::make_unique<MainWindow>();
    window_->setUnsavedChangesQuestion([](MainWindow&) { return QMessageBox::Discard; });
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    document().setRunning(false);
  }
  void TearDown() override {
    for (QMessageBox* box : window_->findChildren<QMessageBox*>())
      box->close();
  }
  SceneDocument& document() { return window_->document(); }
  QUndoStack& undoStack() { return window_->undo().stack(); }
  void open(const QString& path) {
    ASSERT_TRUE(window_->openScenario(path).isEmpty());
    ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 20000));
  }
  // The Solver panel's field `name` ("K", "Max speed"), brought to the front.
  NumberField* solverField(const QString& name) {
    auto* side = window_->findChild<QTabWidget*>("sidePanel");
    for (int tab = 0; side && tab < side->count(); ++tab)
      if (side->tabText(tab) == "Solver")
        side->setCurrentIndex(tab);
    for (NumberField* field : window_->solverPanel()->findChildren<NumberField*>())
      if (field->name() == name)
        return field;
    return nullptr;
  }
  // Types `text` into `field` and leaves it with Return, as a user does.
  static void type(NumberField* field, const QString& text) {
    field->setFocus(Qt::OtherFocusReason);
    field->selectAll();
    QTest::keyClicks(field, text);
    QTest::keyClick(field, Qt::Key_Return);
  }

  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
};

TEST_F(ExampleCopyTest, AnEditedExampleIsSavedUnderItsOwnNameWithItsLesson) {
  open(":/scenarios/example-2.9.json");
  const Scenario example = document().scenario();
  ASSERT_TRUE(example.lesson.has_value());
  ArmModel arm = document().model();
  arm.joints.push_back(Joint{JointType::Revolute, 0.25, std::nullopt});
  ASSERT_TRUE(document().setArm(arm).isEmpty());
  ASSERT_EQ(document().model().dof(), 4);

  const QString path = files_.filePath("four joints.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  const Scenario saved = readScenario(path);
  EXPECT_EQ(saved.name, scenarioNameForFile("four joints"));
  EXPECT_EQ(saved.name, "four-joints");
  EXPECT_EQ(saved.title, "four-joints (based on " + example.title + ")");
  EXPECT_EQ(saved.problem.model.name, "custom 4-joint arm");
  EXPECT_EQ(saved.problem.model.dof(), 4);
  ASSERT_TRUE(saved.lesson.has_value());
  EXPECT_EQ(saved.lesson->steps.size(), example.lesson->steps.size());
  EXPECT_FALSE(window_->hasUnsavedChanges());

  // Saved again under another name, it follows that name; the example stays what it was.
  const QString again = files_.filePath("again.json");
  ASSERT_TRUE(window_->saveScenarioAs(again));
  EXPECT_EQ(readScenario(again).name, "again");
  EXPECT_EQ(readScenario(":/scenarios/example-2.9.json").name, "example-2.9");
}

TEST_F(ExampleCopyTest, AFileOfOnesOwnKeepsItsNameAndTitle) {
  open(":/scenarios/example-2.6.json");
  const QString first = files_.filePath("first.json");
  ASSERT_TRUE(window_->saveScenarioAs(first));
  open(first);
  const Scenario opened = document().scenario();
  ASSERT_TRUE(document().setTarget({0.8, 0.45}).isEmpty());
  ASSERT_TRUE(window_->hasUnsavedChanges());
  const QString second = files_.filePath("second.json");
  ASSERT_TRUE(window_->saveScenarioAs(second));
  const Scenario saved = readScenario(second);
  EXPECT_EQ(saved.name, opened.name);
  EXPECT_EQ(saved.title, opened.title);
}

TEST_F(ExampleCopyTest, TheLiveGainIsAnUndoStepAndTheFileKeepsIt) {
  open(":/scenarios/example-2.6.json");
  const double defaultGain = document().liveOptions().gain;
  NumberField* gain = solverField("K");
  ASSERT_NE(gain, nullptr);
  const int steps = undoStack().count();
  type(gain, "2.5");
  EXPECT_EQ(document().liveOptions().gain, 2.5);
  EXPECT_EQ(document().scenario().live.gain, 2.5);
  EXPECT_EQ(undoStack().count(), steps + 1);
  EXPECT_EQ(undoStack().undoText(), "Change live loop");
  NumberField* speed = solverField("Max speed");
  ASSERT_NE(speed, nullptr);
  type(speed, "0.3");
  EXPECT_EQ(undoStack().count(), steps + 2) << "one step per change";
  EXPECT_EQ(document().liveOptions().maxSpeed, 0.3);

  undoStack().undo();
  EXPECT_EQ(document().liveOptions().maxSpeed, LiveStepOptions{}.maxSpeed);
  EXPECT_EQ(speed->value(), LiveStepOptions{}.maxSpeed) << "the panel shows the undone value";
  undoStack().undo();
  EXPECT_EQ(document().liveOptions().gain, defaultGain);
  undoStack().redo();
  undoStack().redo();

  const QString path = files_.filePath("tuned.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  const Scenario saved = readScenario(path);
  EXPECT_EQ(saved.live.gain, 2.5);
  EXPECT_EQ(saved.live.maxSpeed, 0.3);
  // Another scene brings its own loop; the saved one brings the tuned loop back.
  open(":/scenarios/example-2.9.json");
  EXPECT_EQ(document().liveOptions().gain, defaultGain);
  open(path);
  EXPECT_EQ(document().liveOptions().gain, 2.5);
  EXPECT_EQ(gain->value(), 2.5);
}

TEST_F(ExampleCopyTest, AnUnchangedLoopKeepsTheSavedFileAtVersionOne) {
  // A new scene has no lesson, which would ask for version 2 by itself.
  ASSERT_TRUE(window_->newScene("3R").isEmpty());
  ASSERT_FALSE(document().scenario().lesson.has_value());
  const QString path = files_.filePath("plain.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  QFile file(path);
  ASSERT_TRUE(file.open(QIODevice::ReadOnly));
  const QString text = QString::fromUtf8(file.readAll());
  EXPECT_TRUE(text.contains("\"version\": 1")) << text.left(200).toStdString();
  EXPECT_FALSE(text.contains("\"live\""));
}

}  // namespace example_copy_test
}  // namespace redlab::gui
