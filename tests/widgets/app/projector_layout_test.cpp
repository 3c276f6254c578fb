// The window at a projector's sizes, in normal and presentation (F5) mode: it keeps the size it
// is given, the canvas gets at least half of it, the status line stays inside, and at 1280 px
// every side-panel tab shows without scroll arrows.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QApplication>
#include <QHeaderView>
#include <QScrollBar>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "panels/arm_editor_panel.h"

namespace redlab::gui {
namespace {

struct ProjectorCase {
  int width;
  int height;
  bool presentation;
};

std::string caseName(const ::testing::TestParamInfo<ProjectorCase>& info) {
  return std::to_string(info.param.width) + "x" + std::to_string(info.param.height) +
         (info.param.presentation ? "Presentation" : "Normal");
}

class ProjectorLayout : public ::testing::TestWithParam<ProjectorCase> {};

// The window stopped, in the case's mode, at the case's size and on screen.
void showOnScreen(MainWindow& window, const ProjectorCase& screen) {
  window.document().setRunning(false);
  window.setPresentation(screen.presentation);
  // Presentation fills the screen, which here is the offscreen platform's 800 x 600: the
  // window takes the projector's size itself, as full screen on that projector would give it.
  window.setWindowState(Qt::WindowNoState);
  window.resize(screen.width, screen.height);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
}

QTabWidget* sidePanel(MainWindow& window) {
  return window.findChild<QTabWidget*>("sidePanel");
}

TEST_P(ProjectorLayout, EverythingFitsAndTheCanvasHasHalfTheHeight) {
  const ProjectorCase screen = GetParam();
  MainWindow window;
  ASSERT_NO_FATAL_FAILURE(showOnScreen(window, screen));
  QTest::qWait(50);  // the docks are balanced once the layouts have followed the new size

  // The docks' and controls' minimum sizes must not push the window past the screen.
  EXPECT_LE(window.minimumSizeHint().width(), screen.width);
  EXPECT_LE(window.minimumSizeHint().height(), screen.height);
  EXPECT_EQ(window.width(), screen.width);
  EXPECT_EQ(window.height(), screen.height);

  RecordProperty("canvas_width", window.canvas()->width());
  RecordProperty("canvas_height", window.canvas()->height());
  EXPECT_GE(window.canvas()->height(), screen.height / 2)
      << "canvas " << window.canvas()->width() << " x " << window.canvas()->height();

  const QStatusBar* status = window.statusBar();
  const QRect statusInWindow(status->mapTo(&window, QPoint(0, 0)), status->size());
  EXPECT_TRUE(window.rect().contains(statusInWindow));

  QTabWidget* side = sidePanel(window);
  ASSERT_NE(side, nullptr);
  const QRect sideInWindow(side->mapTo(&window, QPoint(0, 0)), side->size());
  EXPECT_TRUE(window.rect().contains(sideInWindow));
  if (screen.width >= 1280) {
    // No scroll arrows: the bar is as wide as its tabs need.
    const QTabBar* tabs = side->tabBar();
    const QRect last = tabs->tabRect(tabs->count() - 1);
    EXPECT_LE(last.right(), tabs->width()) << "tab bar " << tabs->width() << " px";
  }
  window.setPresentation(false);  // the application font is shared with the next test
}

// The Arm tab: its widgets get the width they need, nothing scrolls
// sideways, and at 1280 px the table's headings show whole, for the book's arm and the
// seven-joint preset.
TEST_P(ProjectorLayout, TheArmTabFitsWithoutScrollingSideways) {
  const ProjectorCase screen = GetParam();
  MainWindow window;
  ASSERT_NO_FATAL_FAILURE(showOnScreen(window, screen));
  QTabWidget* side = sidePanel(window);
  ArmEditorPanel* arm = window.armEditor();
  ASSERT_NE(side, nullptr);
  ASSERT_NE(arm, nullptr);
  for (const char* preset : {"PRR", "7R"}) {
    SCOPED_TRACE(preset);
    const QString refused = window.newScene(preset);
    ASSERT_TRUE(refused.isEmpty()) << refused.toStdString();
    side->setCurrentWidget(arm);
    QTest::qWait(50);  // the layouts follow the new arm and the tab
    EXPECT_LE(arm->minimumSizeHint().width(), arm->width()) << "side panel " << side->width();
    const QRect armInSide(arm->mapTo(side, QPoint(0, 0)), arm->size());
    EXPECT_TRUE(side->rect().contains(armInSide));
    for (const QAbstractScrollArea* area : arm->findChildren<QAbstractScrollArea*>()) {
      EXPECT_EQ(area->horizontalScrollBar()->maximum(), 0) << area->objectName().toStdString();
      EXPECT_FALSE(area->horizontalScrollBar()->isVisible());
    }
    for (const QAbstractButton* button : arm->findChildren<QAbstractButton*>()) {
      if (button->text().isEmpty())
        continue;  // the type boxes' arrows
      EXPECT_GE(button->width(), button->sizeHint().width()) << button->text().toStdString();
    }
    if (screen.width >= 1280) {
      // Below 1280 px the five columns share less than their headings need (they are cut,
      // with the full names in the tooltips), rather than scroll.
      const auto* table = arm->findChild<QTableWidget*>("jointTable");
      ASSERT_NE(table, nullptr);
      const QHeaderView* header = table->horizontalHeader();
      for (int column = 0; column < table->columnCount(); ++column)
        EXPECT_GE(header->sectionSize(column), header->sectionSizeHint(column))
            << "column " << column;
    }
  }
  window.setPresentation(false);  // the application font is shared with the next test
}

INSTANTIATE_TEST_SUITE_P(Screens, ProjectorLayout,
                         ::testing::Values(ProjectorCase{1280, 800, false},
                                           ProjectorCase{1280, 800, true},
                                           ProjectorCase{1024, 700, false},
                                           ProjectorCase{1024, 700, true}),
                         caseName);

}  // namespace
}  // namespace redlab::gui
