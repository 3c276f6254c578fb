// Nothing replaces an edited scene without asking: File > New (and Ctrl+N), Open Recent, an
// example or a lesson double-clicked in the Examples tab ask Save, Discard or Cancel, as a quit
// does. Cancel keeps the scene, its undo history and its file; Save writes first.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QFileDialog>
#include <QListWidget>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QUndoStack>

#include <memory>

#include "document/recent_files.h"
#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/example_browser.h"

namespace redlab::gui {
namespace replace_question_test {

// An unsaved-changes box that nothing answers would hang the whole widget test binary. This
// environment, linked into it, closes any such box a test left to the user and fails that test
// instead, naming what the box asked.
class UnansweredQuestionGuard : public ::testing::Environment {
 public:
  void SetUp() override {
    timer_ = std::make_unique<QTimer>();
    QObject::connect(timer_.get(), &QTimer::timeout, [] {
      auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
      if (box == nullptr || box->objectName() != "unsavedChanges" || answering())
        return;
      ADD_FAILURE() << "an unsaved-changes question was left to the user: "
                    << box->text().toStdString();
      box->button(QMessageBox::Cancel)->click();
    });
    timer_->start(200);
  }
  void TearDown() override { timer_.reset(); }
  /// True while a test answers the real box itself.
  static bool& answering() {
    static bool flag = false;
    return flag;
  }

 private:
  std::unique_ptr<QTimer> timer_;
};

[[maybe_unused]] ::testing::Environment* const kGuard =
    ::testing::AddGlobalTestEnvironment(new UnansweredQuestionGuard);

class ReplaceQuestionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(files_.isValid());
    QSettings().remove(RecentFiles::kSettingsKey);
    window_ = std::make_unique<MainWindow>();
    window_->setUnsavedChangesQuestion([this](MainWindow&) {
      ++questions_;
      return answer_;
    });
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

  // An edit, so that there is something to lose; returns the scene as it then is.
  SceneSnapshot edit() {
    EXPECT_TRUE(document().moveObstacle(0, {0.55, 0.35}).isEmpty());
    EXPECT_TRUE(window_->hasUnsavedChanges());
    return document().snapshot();
  }
  // What must not change when the user cancels.
  struct Kept {
    SceneSnapshot scene;
    int undoSteps;
    QString undoText;
    QString file;
  };
  Kept kept() {
    return {document().snapshot(), undoStack().count(), undoStack().undoText(),
            window_->currentFile()};
  }
  void expectKept(const Kept& before) {
    EXPECT_TRUE(sameSnapshot(document().snapshot(), before.scene));
    EXPECT_EQ(undoStack().count(), before.undoSteps);
    EXPECT_EQ(undoStack().undoText(), before.undoText);
    EXPECT_EQ(window_->currentFile(), before.file);
    EXPECT_TRUE(window_->hasUnsavedChanges());
  }
  // Double-clicks the entry of `name` in the Examples tab, as a user picks an example.
  void doubleClickExample(const QString& name) {
    ExampleBrowser* browser = window_->exampleBrowser();
    auto* side = window_->findChild<QTabWidget*>("sidePanel");
    ASSERT_NE(side, nullptr);
    side->setCurrentWidget(browser);
    QListWidget* list = browser->list();
    int row = -1;
    for (int i = 0; i < list->count(); ++i)
      if (list->item(i)->data(Qt::UserRole).toString().contains(name) ||
          list->item(i)->text().contains(name))
        row = i;
    ASSERT_GE(row, 0) << name.toStdString();
    list->scrollToItem(list->item(row));
    const QPoint centre = list->visualItemRect(list->item(row)).center();
    QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
    QTest::mouseDClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
  }
  QAction* newSceneAction() const {
    auto* menu = window_->findChild<QMenu*>("newSceneMenu");
    return menu == nullptr ? nullptr : menu->findChild<QAction*>("new-PRR");
  }
  bool showsExample(const char* name) const { return window_->document().scenario().name == name; }

  QTemporaryDir files_;
  std::unique_ptr<MainWindow> window_;
  int questions_{0};
  QMessageBox::StandardButton answer_{QMessageBox::Cancel};
};

TEST_F(ReplaceQuestionTest, NothingToLoseMeansNoQuestion) {
  ASSERT_FALSE(window_->hasUnsavedChanges());
  ASSERT_TRUE(window_->openScenario(":/scenarios/example-2.6.json").isEmpty());
  ASSERT_TRUE(window_->newScene("3R").isEmpty());
  EXPECT_EQ(questions_, 0);
  EXPECT_EQ(document().model().dof(), 3);
}

TEST_F(ReplaceQuestionTest, NewAndCtrlNAskAndCancelKeepsSceneHistoryAndFile) {
  const QString path = files_.filePath("mine.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  edit();
  const Kept before = kept();

  QAction* fresh = newSceneAction();
  ASSERT_NE(fresh, nullptr);
  EXPECT_EQ(fresh->shortcut(), QKeySequence(QKeySequence::New));
  fresh->trigger();
  EXPECT_EQ(questions_, 1);
  expectKept(before);

  QTest::keySequence(window_.get(), QKeySequence::New);
  EXPECT_EQ(questions_, 2);
  expectKept(before);

  // Discard: the new scene replaces the edited one.
  answer_ = QMessageBox::Discard;
  fresh->trigger();
  EXPECT_EQ(questions_, 3);
  EXPECT_FALSE(sameSnapshot(document().snapshot(), before.scene));
  EXPECT_TRUE(window_->currentFile().isEmpty());
  // The fresh scene has nothing to lose: replacing it asks nothing.
  EXPECT_FALSE(window_->hasUnsavedChanges());
  ASSERT_TRUE(window_->newScene("4R").isEmpty());
  EXPECT_EQ(questions_, 3);
}

TEST_F(ReplaceQuestionTest, AnExampleOrALessonFromTheExamplesTabAsks) {
  edit();
  const Kept before = kept();
  doubleClickExample("example-2.6");
  EXPECT_EQ(questions_, 1);
  expectKept(before);
  // A scene with a lesson is opened the same way, and asks the same.
  doubleClickExample("compare-pinv-dls");
  EXPECT_EQ(questions_, 2);
  expectKept(before);

  answer_ = QMessageBox::Discard;
  doubleClickExample("compare-pinv-dls");
  EXPECT_EQ(questions_, 3);
  EXPECT_TRUE(showsExample("compare-pinv-dls"));
  ASSERT_TRUE(document().scenario().lesson.has_value());
  EXPECT_FALSE(window_->hasUnsavedChanges());
}

TEST_F(ReplaceQuestionTest, OpenRecentAsksAndCancelOpensNothing) {
  const QString other = files_.filePath("other.json");
  ASSERT_TRUE(window_->openScenario(":/scenarios/example-2.6.json").isEmpty());
  ASSERT_TRUE(window_->saveScenarioAs(other));
  ASSERT_TRUE(window_->openScenario(":/scenarios/example-2.9.json").isEmpty());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document().planning(); }, 20000));
  edit();
  const Kept before = kept();
  EXPECT_FALSE(window_->openRecentFile(other));
  EXPECT_EQ(questions_, 1);
  expectKept(before);
  EXPECT_TRUE(window_->recentFiles().contains(QFileInfo(other).absoluteFilePath()));
}

TEST_F(ReplaceQuestionTest, SaveWritesTheEditToItsFileBeforeTheOpen) {
  const QString path = files_.filePath("kept.json");
  ASSERT_TRUE(window_->saveScenarioAs(path));
  edit();
  answer_ = QMessageBox::Save;
  ASSERT_TRUE(window_->openScenario(":/scenarios/example-2.6.json").isEmpty());
  EXPECT_EQ(questions_, 1);
  EXPECT_TRUE(showsExample("example-2.6"));
  const Scenario saved = readScenario(path);
  ASSERT_FALSE(saved.obstacles.empty());
  EXPECT_NEAR(saved.obstacles[0].centre.x(), 0.55, 1e-12);
  EXPECT_NEAR(saved.obstacles[0].centre.y(), 0.35, 1e-12);
}

TEST_F(ReplaceQuestionTest, SaveWithoutAFileAsksForOneAndCancellingThatCancelsTheOpen) {
  ASSERT_TRUE(window_->currentFile().isEmpty());
  edit();
  const Kept before = kept();
  answer_ = QMessageBox::Save;
  // The Save As dialog opens inside the question's answer; the user closes it.
  bool dialogSeen = false;
  QTimer closer;
  QObject::connect(&closer, &QTimer::timeout, [&dialogSeen] {
    if (auto* dialog = qobject_cast<QFileDialog*>(QApplication::activeModalWidget())) {
      dialogSeen = true;
      dialog->reject();
    }
  });
  closer.start(20);
  EXPECT_TRUE(window_->openScenario(":/scenarios/example-2.6.json").isEmpty());
  closer.stop();
  EXPECT_TRUE(dialogSeen);
  EXPECT_EQ(questions_, 1);
  expectKept(before);
}

TEST_F(ReplaceQuestionTest, TheRealQuestionSaysWhatIsAboutToHappen) {
  window_->setUnsavedChangesQuestion({});
  edit();
  const Kept before = kept();
  QString asked;
  QTimer answerer;
  QObject::connect(&answerer, &QTimer::timeout, [&asked] {
    auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
    if (box == nullptr || box->objectName() != "unsavedChanges")
      return;
    asked = box->text();
    box->button(QMessageBox::Cancel)->click();
  });
  UnansweredQuestionGuard::answering() = true;
  answerer.start(10);
  window_->openScenario(":/scenarios/example-2.6.json");
  answerer.stop();
  UnansweredQuestionGuard::answering() = false;
  EXPECT_TRUE(asked.contains("opening another scene")) << asked.toStdString();
  expectKept(before);
}

}  // namespace replace_question_test
}  // namespace redlab::gui
