// The window at a projector's sizes, in normal and presentation (F5) mode: it keeps the size it
// is given, the canvas gets at least half of it, the status line stays inside, and at 1280 px
// every side-panel tab shows without scroll arrows.
#include <gtest/gtest.h>

#include <QApplication>
#include <QStatusBar>
#include <QTabBar>
#include <QTabWidget>
#include <QTest>

#include "arm_canvas.h"
#include "main_window.h"
#include "scene_document.h"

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

QTabWidget* sidePanel(MainWindow& window) {
  return window.findChild<QTabWidget*>("sidePanel");
}

TEST_P(ProjectorLayout, EverythingFitsAndTheCanvasHasHalfTheHeight) {
  const ProjectorCase screen = GetParam();
  MainWindow window;
  window.document().setRunning(false);
  window.setPresentation(screen.presentation);
  window.resize(screen.width, screen.height);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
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

INSTANTIATE_TEST_SUITE_P(Screens, ProjectorLayout,
                         ::testing::Values(ProjectorCase{1280, 800, false},
                                           ProjectorCase{1280, 800, true},
                                           ProjectorCase{1024, 700, false},
                                           ProjectorCase{1024, 700, true}),
                         caseName);

}  // namespace
}  // namespace redlab::gui
