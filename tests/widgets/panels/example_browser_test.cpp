// The example browser: it lists the built-in scenarios, describes the selected one and asks
// for it to be loaded; the resource it names must load into a scene document.
#include <gtest/gtest.h>

#include <QApplication>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTabWidget>
#include <QTest>
#include <QTextBrowser>

#include <QUndoStack>

#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "document/scene_undo.h"
#include "main_window.h"
#include "panels/example_browser.h"
#include "redlab/scenario/scenario.h"
#include "shipped_scenarios.h"
#include "window_fixture.h"

namespace redlab::gui {
namespace {

// Clicks (or double-clicks) the list entry in `row` where the user would: on its text.
void clickRow(ExampleBrowser& browser, int row, bool twice = false) {
  QListWidget* list = browser.list();
  const QPoint centre = list->visualItemRect(list->item(row)).center();
  QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
  // A real double-click is a click and then a double-click event (QTest's mouseDClick alone
  // lacks the first press, which the list needs to know which entry was hit).
  if (twice)
    QTest::mouseDClick(list->viewport(), Qt::LeftButton, Qt::NoModifier, centre);
}

class ExampleBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    browser_.resize(500, 600);
    browser_.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&browser_));
  }
  ExampleBrowser browser_;
};

TEST_F(ExampleBrowserTest, ListsTheBuiltInExamplesByTitle) {
  const std::vector<ExampleEntry> examples = builtInExamples();
  // Every shipped scenario is built in (resources/scenarios.qrc), listed once by its title.
  ASSERT_EQ(examples.size(), samples::kShippedScenarios.size());
  ASSERT_EQ(browser_.entries().size(), examples.size());
  int entryRows = 0;
  for (int row = 0; row < browser_.list()->count(); ++row) {
    const ExampleEntry* entry = browser_.entryAt(row);
    if (entry == nullptr)
      continue;
    ++entryRows;
    EXPECT_EQ(browser_.list()->item(row)->text(), entry->title);
    EXPECT_EQ(browser_.list()->item(row)->toolTip(), entry->name);
    EXPECT_EQ(browser_.rowOf(entry->name), row);
  }
  EXPECT_EQ(entryRows, static_cast<int>(examples.size()));
  const int first = browser_.rowOf(browser_.entries().front().name);
  EXPECT_EQ(browser_.list()->currentRow(), first) << "a description is shown from the start";
  EXPECT_TRUE(browser_.loadButton()->isEnabled());
}

TEST_F(ExampleBrowserTest, SelectingAnEntryShowsWhatToWatchFor) {
  const int row = 3;
  clickRow(browser_, row);
  ASSERT_EQ(browser_.list()->currentRow(), row);
  ASSERT_NE(browser_.entryAt(row), nullptr);
  const ExampleEntry& entry = *browser_.entryAt(row);
  const QString shown = browser_.descriptionView()->toPlainText().simplified();
  EXPECT_TRUE(shown.contains(entry.description.simplified())) << shown.toStdString();
  EXPECT_TRUE(shown.contains(entry.title.simplified()));
  EXPECT_TRUE(browser_.descriptionView()->isReadOnly());
}

TEST_F(ExampleBrowserTest, LoadButtonRequestsTheSelectedResourceWhichLoads) {
  const int row = 5;
  clickRow(browser_, row);
  QSignalSpy requests(&browser_, &ExampleBrowser::loadRequested);
  QTest::mouseClick(browser_.loadButton(), Qt::LeftButton);
  ASSERT_EQ(requests.count(), 1);
  const QString resource = requests.at(0).at(0).toString();
  ASSERT_NE(browser_.entryAt(row), nullptr);
  EXPECT_EQ(resource, browser_.entryAt(row)->resource);

  SceneDocument document;
  EXPECT_TRUE(document.loadScenario(readScenario(resource)).isEmpty());
  EXPECT_EQ(QString::fromStdString(document.scenario().name), browser_.entryAt(row)->name);
  EXPECT_FALSE(document.statusIsError()) << document.statusMessage().toStdString();
}

TEST_F(ExampleBrowserTest, DoubleClickLoadsOnce) {
  QSignalSpy requests(&browser_, &ExampleBrowser::loadRequested);
  clickRow(browser_, 1, true);
  ASSERT_EQ(requests.count(), 1);
  EXPECT_EQ(requests.at(0).at(0).toString(), browser_.entryAt(1)->resource);
}

TEST_F(ExampleBrowserTest, OpenFileButtonAsksForAFile) {
  QSignalSpy requests(&browser_, &ExampleBrowser::openFileRequested);
  QSignalSpy loads(&browser_, &ExampleBrowser::loadRequested);
  QTest::mouseClick(browser_.openFileButton(), Qt::LeftButton);
  EXPECT_EQ(requests.count(), 1);
  EXPECT_EQ(loads.count(), 0);
}

// The keyboard loads an entry, and the list marks the one that is loaded.

// A scene as the document would hand it to markLoaded(): a name, a title, a description.
Scenario sceneNamed(const QString& name) {
  Scenario scene;
  scene.name = name.toStdString();
  scene.title = "Scene " + scene.name;
  scene.description = "What " + scene.name + " shows";
  return scene;
}

TEST_F(ExampleBrowserTest, EnterInTheListLoadsTheSelectedEntry) {
  clickRow(browser_, 4);
  QSignalSpy requests(&browser_, &ExampleBrowser::loadRequested);
  ASSERT_TRUE(browser_.list()->hasFocus());
  QTest::keyClick(browser_.list(), Qt::Key_Down);
  QTest::keyClick(browser_.list(), Qt::Key_Return);
  ASSERT_EQ(requests.count(), 1);
  EXPECT_EQ(requests.at(0).at(0).toString(), browser_.entryAt(5)->resource);
  QTest::keyClick(browser_.list(), Qt::Key_Enter);  // the keypad's
  EXPECT_EQ(requests.count(), 2);
}

TEST_F(ExampleBrowserTest, MarksTheLoadedEntryAndOnlyIt) {
  const int row = browser_.rowOf("example-2.9");
  ASSERT_GE(row, 0);
  browser_.markLoaded(sceneNamed("example-2.9"));
  EXPECT_EQ(browser_.loadedRow(), row);
  EXPECT_TRUE(browser_.list()->item(row)->font().bold());
  EXPECT_EQ(browser_.list()->item(row)->text(), browser_.entryAt(row)->title);
  browser_.markLoaded(sceneNamed("problem-2.7"));
  EXPECT_EQ(browser_.loadedRow(), browser_.rowOf("problem-2.7"));
  EXPECT_FALSE(browser_.list()->item(row)->font().bold());
  browser_.markLoaded(sceneNamed("my-own-scene"));
  EXPECT_EQ(browser_.loadedRow(), -1);
  for (int i = 0; i < browser_.list()->count(); ++i) {
    if (browser_.entryAt(i) != nullptr) {
      EXPECT_FALSE(browser_.list()->item(i)->font().bold());
    }
  }
}

TEST_F(ExampleBrowserTest, TheLoadButtonStaysInPlaceAndInView) {
  // Whatever the entry (long descriptions or short), the button does not move, and in a short
  // panel (a projector's side dock) it is still inside the browser.
  browser_.resize(360, 320);
  QApplication::processEvents();
  const QRect first(browser_.loadButton()->mapTo(&browser_, QPoint(0, 0)),
                    browser_.loadButton()->size());
  for (int row = 0; row < browser_.list()->count(); ++row) {
    clickRow(browser_, row);
    QApplication::processEvents();
    const QRect now(browser_.loadButton()->mapTo(&browser_, QPoint(0, 0)),
                    browser_.loadButton()->size());
    EXPECT_EQ(now, first) << "row " << row;
  }
  EXPECT_TRUE(browser_.rect().contains(first));
  // Right under the list, next to what it loads.
  const int listBottom =
      browser_.list()->mapTo(&browser_, QPoint(0, browser_.list()->height())).y();
  EXPECT_LT(first.top() - listBottom, 20);
}

class ExamplesInTheWindowTest : public test::WindowTest {
 protected:
  ExampleBrowser& browser() { return *window_.exampleBrowser(); }
};

TEST_F(ExamplesInTheWindowTest, TheListMarksTheSceneOnScreen) {
  EXPECT_EQ(browser().loadedRow(), -1) << "the start-up scene is none of the examples";
  const int row = browser().rowOf("example-2.9");
  browser().list()->setCurrentRow(row);
  QTest::mouseClick(browser().loadButton(), Qt::LeftButton);
  ASSERT_EQ(document().scenario().name, "example-2.9");
  EXPECT_EQ(browser().loadedRow(), row);
  window_.undo().stack().undo();  // back to the start-up scene
  EXPECT_EQ(browser().loadedRow(), -1);
}

// Each opens in its lesson's first step; these three start with the comparison on screen.
TEST_F(ExamplesInTheWindowTest, ACompareExampleOpensPlannedInTrajectoryMode) {
  for (const char* name :
       {"compare-sns-dls", "compare-joint-limits", "compare-obstacle-avoidance"}) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(window_.openScenario(QString(":/scenarios/%1.json").arg(name)).isEmpty());
    EXPECT_EQ(document().mode(), RunMode::Trajectory);
    ASSERT_TRUE(document().trajectory().has_value());
    EXPECT_EQ(document().trajectory()->size(), document().scenario().plan.intervals + 1);
    ASSERT_FALSE(document().ghosts().empty());
    for (const GhostArm& ghost : document().ghosts())
      EXPECT_TRUE(ghost.run.has_value()) << ghost.label;
  }
  // A plain example with a trajectory opens on its run too.
  ASSERT_TRUE(window_.openScenario(":/scenarios/example-2.9.json").isEmpty());
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_TRUE(document().ghosts().empty());
}

// The Examples tab in front, as a user sees it, with `name` selected.
int showEntry(MainWindow& window, const QString& name) {
  ExampleBrowser& browser = *window.exampleBrowser();
  for (QWidget* parent = browser.parentWidget(); parent; parent = parent->parentWidget())
    if (auto* tabs = qobject_cast<QTabWidget*>(parent)) {
      tabs->setCurrentWidget(&browser);
      break;
    }
  QApplication::processEvents();
  const int row = browser.rowOf(name);
  browser.list()->scrollToItem(browser.list()->item(row));
  return row;
}

TEST_F(ExamplesInTheWindowTest, ADoubleClickOpensTheBooksRunAtTheStartAndSpacePlaysIt) {
  // The live loop first takes the start-up arm somewhere: the example's run must not care.
  document().setRunning(false);
  for (int k = 0; k < 30; ++k)
    document().step();
  const int row = showEntry(window_, "example-2.6");
  ASSERT_GE(row, 0);
  clickRow(browser(), row, true);
  ASSERT_EQ(document().scenario().name, "example-2.6");
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  ASSERT_TRUE(document().trajectory().has_value());
  EXPECT_FALSE(document().running()) << "opened paused";
  EXPECT_EQ(document().cursor(), 0);
  const TrajectoryResult& run = *document().trajectory();
  EXPECT_EQ(run.history.time(0), 0.0);
  EXPECT_EQ(Eigen::VectorXd(run.history.q().col(0)), Eigen::VectorXd::Zero(3));
  EXPECT_EQ(document().posture(), Eigen::VectorXd::Zero(3));
  EXPECT_EQ(window_.undo().stack().undoText(), "Open scene") << "one action, one undo step";
  // Space plays it, with the focus where the double-click left it (the list).
  QWidget* focus = QApplication::focusWidget();
  ASSERT_NE(focus, nullptr);
  QTest::keyClick(focus, Qt::Key_Space);
  EXPECT_TRUE(document().running());
  for (int k = 0; k < 6; ++k)
    document().step();
  EXPECT_GT(document().cursor(), 0);
  EXPECT_EQ(document().scenario().name, "example-2.6") << "Space did not load anything";
  QTest::keyClick(QApplication::focusWidget(), Qt::Key_Space);
  EXPECT_FALSE(document().running());
}

TEST_F(ExamplesInTheWindowTest, SpacePlaysRightAfterTheLoadButtonOpenedTheRun) {
  const int row = showEntry(window_, "example-2.9");
  browser().list()->setCurrentRow(row);
  QTest::mouseClick(browser().loadButton(), Qt::LeftButton);
  ASSERT_EQ(document().scenario().name, "example-2.9");
  ASSERT_EQ(document().mode(), RunMode::Trajectory);
  QWidget* focus = QApplication::focusWidget();
  ASSERT_NE(focus, nullptr);
  QTest::keyClick(focus, Qt::Key_Space);
  EXPECT_TRUE(document().running());
  document().setRunning(false);
}

TEST_F(ExamplesInTheWindowTest, ARateExampleOpensInTheRatesView) {
  const int row = showEntry(window_, "example-2.3");
  ASSERT_GE(row, 0);
  clickRow(browser(), row, true);
  ASSERT_EQ(document().scenario().name, "example-2.3");
  EXPECT_EQ(document().mode(), RunMode::Rates);
  EXPECT_FALSE(document().trajectory().has_value());
}

TEST_F(ExamplesInTheWindowTest, ResetAndOpenRecentBringBackAComparisonPlanned) {
  const QString path = QString::fromStdString(findScenario("compare-pinv-dls"));
  ASSERT_TRUE(window_.openRecentFile(path));
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  ASSERT_TRUE(document().trajectory().has_value());
  // Back to live and a moved target: Reset to the example opens the comparison planned again.
  ASSERT_TRUE(document().setMode(RunMode::Live).isEmpty());
  ASSERT_TRUE(document().setTarget(document().target() + Eigen::Vector2d(0.1, 0.0)).isEmpty());
  ASSERT_TRUE(window_.resetToLoadedScene().isEmpty());
  EXPECT_EQ(document().mode(), RunMode::Trajectory);
  EXPECT_TRUE(document().trajectory().has_value());
}

}  // namespace
}  // namespace redlab::gui
