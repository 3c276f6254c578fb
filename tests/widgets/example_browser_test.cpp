// The example browser: it lists the built-in scenarios, describes the selected one and asks
// for it to be loaded; the resource it names must load into a scene document.
#include <gtest/gtest.h>

#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTextBrowser>

#include "example_browser.h"
#include "scenario_library.h"
#include "scene_document.h"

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
  ASSERT_EQ(examples.size(), 17u);
  ASSERT_EQ(browser_.list()->count(), 17);
  for (int row = 0; row < 7; ++row) {
    EXPECT_EQ(browser_.list()->item(row)->text(), examples[row].title);
    EXPECT_EQ(browser_.list()->item(row)->toolTip(), examples[row].name);
  }
  EXPECT_EQ(browser_.list()->currentRow(), 0) << "a description is shown from the start";
  EXPECT_TRUE(browser_.loadButton()->isEnabled());
}

TEST_F(ExampleBrowserTest, SelectingAnEntryShowsWhatToWatchFor) {
  const int row = 3;
  clickRow(browser_, row);
  ASSERT_EQ(browser_.list()->currentRow(), row);
  const ExampleEntry& entry = browser_.entries()[row];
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
  EXPECT_EQ(resource, browser_.entries()[row].resource);

  SceneDocument document;
  EXPECT_TRUE(document.loadScenario(readScenario(resource)).isEmpty());
  EXPECT_EQ(QString::fromStdString(document.scenario().name), browser_.entries()[row].name);
  EXPECT_FALSE(document.statusIsError()) << document.statusMessage().toStdString();
}

TEST_F(ExampleBrowserTest, DoubleClickLoadsOnce) {
  QSignalSpy requests(&browser_, &ExampleBrowser::loadRequested);
  clickRow(browser_, 1, true);
  ASSERT_EQ(requests.count(), 1);
  EXPECT_EQ(requests.at(0).at(0).toString(), browser_.entries()[1].resource);
}

TEST_F(ExampleBrowserTest, OpenFileButtonAsksForAFile) {
  QSignalSpy requests(&browser_, &ExampleBrowser::openFileRequested);
  QSignalSpy loads(&browser_, &ExampleBrowser::loadRequested);
  QTest::mouseClick(browser_.openFileButton(), Qt::LeftButton);
  EXPECT_EQ(requests.count(), 1);
  EXPECT_EQ(loads.count(), 0);
}

}  // namespace
}  // namespace redlab::gui
