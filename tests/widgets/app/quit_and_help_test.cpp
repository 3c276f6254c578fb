// Leaving the window (File > Quit, Ctrl+Q, closing it), Help > About and Canvas key, and
// Run > Reset to the example. QSettings are isolated for the whole binary by files_test.cpp.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <memory>

#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "help_texts.h"
#include "main_window.h"
#include "panels/lesson_panel.h"

namespace redlab::gui {
namespace {

class QuitAndHelpTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(files_.isValid());
    window_ = std::make_unique<MainWindow>();
    // Every question is answered here unless a test says otherwise: nothing may block.
    window_->setUnsavedChangesQuestion([this](MainWindow&) {
      ++questions_;
      return answer_;
    });
    window_->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window_.get()));
    document().setRunning(false);
    // What closing writes; removed so that a test sees whether this window wrote it.
    QSettings().remove("window");
  }
  void TearDown() override {
    for (QMessageBox* box : window_->findChildren<QMessageBox*>())
      box->close();
  }

  SceneDocument& document() { return window_->document(); }
  QUndoStack& undoStack() { return window_->undo().stack(); }
  // The action `text` of the menu `menu` (texts with their & as the menus spell them).
  QAction* action(const QString& menu, const QString& text) const {
    for (QAction* entry : window_->menuBar()->actions())
      if (entry->text() == menu)
        for (QAction* item : entry->menu()->actions())
          if (item->text() == text)
            return item;
    return nullptr;
  }
  static bool settingsWritten() {
    const QSettings settings;
    return settings.contains("window/geometry") && settings.contains("window/state");
  }
  void quit() {
    QAction* quitAction = action("&File", "&Quit");
    ASSERT_NE(quitAction, nullptr);
    EXPECT_EQ(quitAction->shortcut(), QKeySequence(QKeySequence::Quit));
    quitAction->trigger();
  }

  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
  int questions_{0};
  QMessageBox::StandardButton answer_{QMessageBox::Cancel};
};

TEST_F(QuitAndHelpTest, QuitWithAnUnsavedEditAsksAndCancelKeepsTheWindow) {
  ASSERT_TRUE(document().moveObstacle(0, {0.55, 0.35}).isEmpty());
  ASSERT_TRUE(window_->hasUnsavedChanges());
  answer_ = QMessageBox::Cancel;
  quit();
  EXPECT_EQ(questions_, 1);
  EXPECT_TRUE(window_->isVisible());
  EXPECT_FALSE(settingsWritten());  // a cancelled quit is no quit

  // The window's own close button goes the same way; Discard lets it close.
  answer_ = QMessageBox::Discard;
  EXPECT_TRUE(window_->close());
  EXPECT_EQ(questions_, 2);
  EXPECT_FALSE(window_->isVisible());
  EXPECT_TRUE(settingsWritten());
}

TEST_F(QuitAndHelpTest, QuitSavesTheSettingsWithoutAskingWhenNothingChanged) {
  ASSERT_FALSE(window_->hasUnsavedChanges());
  ASSERT_FALSE(settingsWritten());
  quit();
  EXPECT_EQ(questions_, 0);
  EXPECT_FALSE(window_->isVisible());
  EXPECT_TRUE(settingsWritten());
}

TEST_F(QuitAndHelpTest, SaveWritesTheEditBeforeQuitting) {
  const QString path = files_.filePath("quit.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  ASSERT_TRUE(document().moveObstacle(0, {0.55, 0.35}).isEmpty());
  answer_ = QMessageBox::Save;
  quit();
  EXPECT_EQ(questions_, 1);
  EXPECT_FALSE(window_->isVisible());
  EXPECT_FALSE(window_->hasUnsavedChanges());
  const Scenario saved = readScenario(path);
  ASSERT_FALSE(saved.obstacles.empty());
  EXPECT_NEAR(saved.obstacles[0].centre.x(), 0.55, 1e-12);
  EXPECT_NEAR(saved.obstacles[0].centre.y(), 0.35, 1e-12);
}

TEST_F(QuitAndHelpTest, TheRealQuestionOffersSaveDiscardCancel) {
  window_->setUnsavedChangesQuestion({});  // the app's own modal box
  ASSERT_TRUE(document().setTarget({0.8, 0.45}).isEmpty());
  QStringList buttons;
  // Answers the modal box from inside its event loop; a timer that finds no box does nothing.
  QTimer answerer;
  QObject::connect(&answerer, &QTimer::timeout, [&buttons] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr || box->objectName() != "unsavedChanges")
      return;
    for (QAbstractButton* button : box->buttons())
      buttons.append(box->standardButton(button) == QMessageBox::Save      ? "Save"
                     : box->standardButton(button) == QMessageBox::Discard ? "Discard"
                     : box->standardButton(button) == QMessageBox::Cancel  ? "Cancel"
                                                                           : "other");
    box->button(QMessageBox::Cancel)->click();
  });
  answerer.start(10);
  quit();
  answerer.stop();
  buttons.sort();
  EXPECT_EQ(buttons, QStringList({"Cancel", "Discard", "Save"}));
  EXPECT_TRUE(window_->isVisible());
  EXPECT_FALSE(settingsWritten());
}

TEST_F(QuitAndHelpTest, AboutNamesTheVersionTheChapterAndTheFourLicences) {
  QAction* about = action("&Help", "&About Redundancy Lab");
  ASSERT_NE(about, nullptr);
  about->trigger();
  QMessageBox* box = window_->findChild<QMessageBox*>("about");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  const QString text = box->text();
  EXPECT_FALSE(applicationVersionText().isEmpty());
  EXPECT_TRUE(text.contains("Redundancy Lab " + applicationVersionText()));
  for (const char* expected : {"Qt", "LGPL v3", "QCustomPlot", "GPL v3", "Box2D", "MIT", "Eigen",
                               "MPL 2", "Chapter 2, Redundant Manipulators", "Patel", "Shadpey",
                               "Control of Redundant Manipulators: Theory and Experiments"})
    EXPECT_TRUE(text.contains(expected)) << expected << " missing from: " << text.toStdString();
}

TEST_F(QuitAndHelpTest, CanvasKeyExplainsTheHandlesAndColours) {
  QAction* key = action("&Help", "Canvas &key");
  ASSERT_NE(key, nullptr);
  key->trigger();
  QMessageBox* box = window_->findChild<QMessageBox*>("canvasKey");
  ASSERT_NE(box, nullptr);
  EXPECT_TRUE(box->isVisible());
  const QString text = box->text();
  for (const char* expected : {"red cross-hair circle is the target", "Grey discs",
                               "surface of influence", "<b>Squares</b> are the limits",
                               "<b>circles</b> the edges of the buffers", "<b>red gauge</b>"})
    EXPECT_TRUE(text.contains(expected)) << expected << " missing from: " << text.toStdString();
}

TEST_F(QuitAndHelpTest, ResetToTheExampleBringsBackTheLoadedSceneAsOneUndoStep) {
  ASSERT_TRUE(window_->openScenario(":/scenarios/example-2.9.json").isEmpty());
  // Its lesson's first step plans the run: the scene as opened is the one it shows.
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 20000));
  const SceneSnapshot loaded = document().snapshot();
  ASSERT_TRUE(document().moveObstacle(0, {0.55, 0.35}).isEmpty());
  ASSERT_TRUE(document().setTarget({0.8, 0.45}).isEmpty());
  ASSERT_TRUE(document().setTaskEnabled(SceneTask::Obstacles, false).isEmpty());
  for (int k = 0; k < 20; ++k)
    document().step();  // a live posture away from the file's
  const SceneSnapshot edited = document().snapshot();
  ASSERT_FALSE(sameSnapshot(edited, loaded));
  const int steps = undoStack().count();

  QAction* reset = action("&Run", "Reset to the &example");
  ASSERT_NE(reset, nullptr);
  reset->trigger();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 20000));
  EXPECT_TRUE(sameSnapshot(document().snapshot(), loaded));
  EXPECT_EQ(undoStack().count(), steps + 1);
  EXPECT_EQ(undoStack().undoText(), "Reset to the example");

  undoStack().undo();
  EXPECT_TRUE(sameSnapshot(document().snapshot(), edited));
  // Redo brings back the scene the reset loaded, as the file has it; the lesson's first step,
  // which is no undo step, is then one click away.
  undoStack().redo();

  // Already as loaded: nothing to reset, no empty step.
  const int after = undoStack().count();
  reset->trigger();
  EXPECT_EQ(undoStack().count(), after);
  window_->lessonPanel()->backToStep();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 20000));
  EXPECT_TRUE(sameSnapshot(document().snapshot(), loaded));
  EXPECT_EQ(undoStack().count(), after);
}

}  // namespace
}  // namespace redlab::gui
