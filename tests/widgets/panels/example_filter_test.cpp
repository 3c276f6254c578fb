// The Examples list in groups, with a filter box: each entry stands under its group's heading,
// typing keeps the entries whose name or title holds the text (and never reaches the window's
// single-key shortcuts), Esc clears it; and the description always belongs to the selection or
// the scene on screen, through loads and undo.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QLineEdit>
#include <QListWidget>
#include <QMenu>
#include <QMenuBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>
#include <QTextBrowser>
#include <QUndoStack>

#include <memory>
#include <set>
#include <vector>

#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/example_browser.h"
#include "redlab/scenario/scenario_group.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

QString shownText(const ExampleBrowser& browser) {
  return browser.descriptionView()->toPlainText().simplified();
}

// Brings the tab that holds `widget` to the front, as a user's click on it does.
void showTabOf(QWidget& window, QWidget& widget) {
  for (QWidget* parent = widget.parentWidget(); parent != nullptr; parent = parent->parentWidget())
    if (auto* tabs = qobject_cast<QTabWidget*>(parent)) {
      tabs->setCurrentWidget(&widget);
      break;
    }
  QApplication::processEvents();
  ASSERT_TRUE(widget.isVisible()) << window.windowTitle().toStdString();
}

// The rows the list shows an entry in.
std::vector<int> shownEntryRows(const ExampleBrowser& browser) {
  std::vector<int> rows;
  for (int row = 0; row < browser.list()->count(); ++row)
    if (browser.entryAt(row) != nullptr && !browser.list()->isRowHidden(row))
      rows.push_back(row);
  return rows;
}

class ExampleFilterTest : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_.resize(500, 600);
    browser_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&browser_));
  }
  ExampleBrowser browser_;
};

TEST_F(ExampleFilterTest, EveryEntryStandsUnderItsGroupsHeadingAndHeadingsCannotBeSelected) {
  QListWidget* list = browser_.list();
  QString heading;
  int headings = 0;
  for (int row = 0; row < list->count(); ++row) {
    const ExampleEntry* entry = browser_.entryAt(row);
    if (entry == nullptr) {
      heading = list->item(row)->text();
      ++headings;
      EXPECT_FALSE(list->item(row)->flags() & Qt::ItemIsSelectable) << heading.toStdString();
      continue;
    }
    SCOPED_TRACE(entry->name.toStdString());
    EXPECT_NE(entry->group, ScenarioGroup::Other);
    EXPECT_EQ(heading, QString::fromUtf8(scenarioGroupTitle(entry->group)));
  }
  EXPECT_EQ(headings, 4) << "examples, problems, comparisons, paths";
  // The keyboard passes a heading by: Down from the last example lands on the first problem.
  const int lastExample = browser_.rowOf("example-2.9");
  list->setFocus();
  list->setCurrentRow(lastExample);
  QTest::keyClick(list, Qt::Key_Down);
  ASSERT_NE(browser_.entryAt(list->currentRow()), nullptr);
  EXPECT_EQ(browser_.entryAt(list->currentRow())->group, ScenarioGroup::Problems);
}

// Every entry is shown exactly when its name or title holds `text` (in any case), and every
// heading exactly when its group keeps an entry.
void expectFilteredBy(const ExampleBrowser& browser, const QString& text) {
  std::set<ScenarioGroup> kept;
  for (int row = 0; row < browser.list()->count(); ++row) {
    const ExampleEntry* entry = browser.entryAt(row);
    if (entry == nullptr)
      continue;
    const bool holds = entry->title.contains(text, Qt::CaseInsensitive) ||
                       entry->name.contains(text, Qt::CaseInsensitive);
    EXPECT_EQ(!browser.list()->isRowHidden(row), holds) << entry->name.toStdString();
    if (holds)
      kept.insert(entry->group);
  }
  for (int row = 0; row < browser.list()->count(); ++row) {
    if (browser.entryAt(row) != nullptr)
      continue;
    const QString heading = browser.list()->item(row)->text();
    bool groupKept = false;
    for (ScenarioGroup group : kept)
      groupKept = groupKept || heading == scenarioGroupTitle(group);
    EXPECT_EQ(!browser.list()->isRowHidden(row), groupKept) << heading.toStdString();
  }
}

TEST_F(ExampleFilterTest, TypingKeepsTheEntriesWhoseNameOrTitleHoldsIt) {
  QLineEdit* filter = browser_.filterField();
  QTest::keyClicks(filter, "2.7");
  expectFilteredBy(browser_, "2.7");
  const std::vector<int> rows = shownEntryRows(browser_);
  ASSERT_GE(rows.size(), 2u);
  EXPECT_FALSE(browser_.list()->isRowHidden(browser_.rowOf("example-2.7")));
  EXPECT_FALSE(browser_.list()->isRowHidden(browser_.rowOf("problem-2.7")));
  EXPECT_TRUE(browser_.list()->isRowHidden(browser_.rowOf("example-2.6")));
  // A match is selected, and the description is its own.
  const ExampleEntry* selected = browser_.entryAt(browser_.list()->currentRow());
  ASSERT_NE(selected, nullptr);
  EXPECT_FALSE(browser_.list()->isRowHidden(browser_.list()->currentRow()));
  EXPECT_TRUE(shownText(browser_).contains(selected->description.simplified()));

  // By title, in any case.
  filter->clear();
  QTest::keyClicks(filter, "OBSTACLE");
  EXPECT_FALSE(shownEntryRows(browser_).empty());
  expectFilteredBy(browser_, "obstacle");
}

TEST_F(ExampleFilterTest, EscClearsTheFilterAndNoMatchLeavesNothingToLoad) {
  QLineEdit* filter = browser_.filterField();
  filter->setFocus();
  QTest::keyClicks(filter, "no such scene");
  EXPECT_TRUE(shownEntryRows(browser_).empty());
  EXPECT_FALSE(browser_.loadButton()->isEnabled());
  QSignalSpy loads(&browser_, &ExampleBrowser::loadRequested);
  QTest::keyClick(filter, Qt::Key_Return);
  EXPECT_EQ(loads.count(), 0);
  QTest::keyClick(filter, Qt::Key_Escape);
  EXPECT_TRUE(filter->text().isEmpty());
  EXPECT_EQ(shownEntryRows(browser_).size(), browser_.entries().size());
  for (int row = 0; row < browser_.list()->count(); ++row)
    EXPECT_FALSE(browser_.list()->isRowHidden(row));
  // Enter in the filter loads the selected match.
  QTest::keyClicks(filter, "example-2.8");
  QTest::keyClick(filter, Qt::Key_Return);
  ASSERT_EQ(loads.count(), 1);
  EXPECT_EQ(loads.at(0).at(0).toString(), ":/scenarios/example-2.8.json");
}

class ExampleFilterInTheWindow : public ::testing::Test {
 protected:
  void SetUp() override {
    window_ = std::make_unique<MainWindow>();
    window_->show();
    QApplication::setActiveWindow(window_.get());
    ASSERT_TRUE(QTest::qWaitForWindowActive(window_.get()));
    window_->setPresentation(false);
    document().setRunning(false);
  }
  SceneDocument& document() { return window_->document(); }
  ExampleBrowser& browser() { return *window_->exampleBrowser(); }
  // Every checkable action of the menu bar, checked or not.
  std::vector<std::pair<QAction*, bool>> toggles() const {
    std::vector<std::pair<QAction*, bool>> states;
    for (QAction* menu : window_->menuBar()->actions())
      if (menu->menu() != nullptr)
        for (QAction* action : menu->menu()->actions())
          if (action->isCheckable())
            states.emplace_back(action, action->isChecked());
    return states;
  }

  std::unique_ptr<MainWindow> window_;
};

TEST_F(ExampleFilterInTheWindow, TypingInTheFilterTriggersNoSingleKeyShortcut) {
  showTabOf(*window_, browser());
  QLineEdit* filter = browser().filterField();
  filter->setFocus(Qt::OtherFocusReason);
  ASSERT_EQ(QApplication::focusWidget(), filter);
  const auto before = toggles();
  ASSERT_FALSE(before.empty());
  const Eigen::VectorXd posture = document().posture();
  const RunMode mode = document().mode();
  // p, m, n, w, s, d, l and f are the window's one-key shortcuts; the space plays.
  QTest::keyClicks(filter, "pmnwsdlf ");
  EXPECT_EQ(filter->text(), "pmnwsdlf ");
  for (const auto& [action, checked] : before)
    EXPECT_EQ(action->isChecked(), checked) << action->text().toStdString();
  EXPECT_FALSE(document().running());
  EXPECT_EQ(document().mode(), mode);
  EXPECT_EQ(document().posture(), posture);
  QTest::keyClick(filter, Qt::Key_Escape);
  EXPECT_TRUE(filter->text().isEmpty());
}

TEST_F(ExampleFilterInTheWindow, TheDescriptionFollowsTheLoadedSceneThroughLoadsAndUndo) {
  const QString startUp = QString::fromStdString(document().scenario().title);
  ASSERT_TRUE(window_->openScenario(":/scenarios/example-2.7.json").isEmpty());
  const QString first = QString::fromStdString(document().scenario().description).simplified();
  EXPECT_TRUE(shownText(browser()).contains(first));
  ASSERT_TRUE(window_->openScenario(":/scenarios/example-2.9.json").isEmpty());
  const QString second = QString::fromStdString(document().scenario().description).simplified();
  ASSERT_NE(first, second);
  EXPECT_TRUE(shownText(browser()).contains(second));
  EXPECT_FALSE(shownText(browser()).contains(first));
  window_->undo().stack().undo();
  ASSERT_EQ(document().scenario().name, "example-2.7");
  EXPECT_TRUE(shownText(browser()).contains(first));
  EXPECT_FALSE(shownText(browser()).contains(second));
  // Back to the start-up scene, which is none of the entries: nothing is selected, and the
  // description is that scene's, not Example 2.7's.
  window_->undo().stack().undo();
  ASSERT_EQ(QString::fromStdString(document().scenario().title), startUp);
  EXPECT_EQ(browser().loadedRow(), -1);
  EXPECT_EQ(browser().entryAt(browser().list()->currentRow()), nullptr);
  EXPECT_FALSE(shownText(browser()).contains(first));
  EXPECT_TRUE(shownText(browser()).contains(startUp.simplified()))
      << shownText(browser()).toStdString();
  // Selecting an entry shows that entry's description beside the scene on screen.
  browser().list()->setCurrentRow(browser().rowOf("example-2.9"));
  EXPECT_TRUE(shownText(browser()).contains(second));
}

}  // namespace
}  // namespace redlab::gui
