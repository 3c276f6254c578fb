// Settings restored on another screen: a layout saved on a 1024 x 700 projector in presentation
// mode and restored on a larger one (a 2560 x 1600 projector at scale 2 is 1280 x 800 to the
// app) is shared out again for the window it now has, the plots' titles are whole and their
// legends are there from the start.
#include <gtest/gtest.h>

#include <QSettings>
#include <QTest>

#include <qcustomplot.h>

#include "canvas/arm_canvas.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "plots/plot_panel.h"
#include "screen_fit.h"

namespace redlab::gui {
namespace {

QDockWidget* plotDock(MainWindow& window) {
  return window.findChild<QDockWidget*>("plotDock");
}

// Saves the settings of a window closed at `size` in presentation mode.
void saveAt(const QSize& size) {
  MainWindow window;
  window.setUnsavedChangesQuestion([](MainWindow&) { return QMessageBox::Discard; });
  window.document().setRunning(false);
  window.setPresentation(true);
  window.resize(size);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QTest::qWait(100);  // balanced for this size
  ASSERT_TRUE(window.close());
  window.setPresentation(false);  // the application font is shared with the next test
}

TEST(RestoredLayout, SettingsSavedOnASmallProjectorAreRebalancedOnALargerOne) {
  QSettings().remove("window");
  ASSERT_NO_FATAL_FAILURE(saveAt(QSize(1024, 700)));
  ASSERT_TRUE(QSettings().contains("window/state"));
  // The docks' layout saved under F5 is the squashed one; restored in presentation the window
  // would go full screen on the offscreen platform's 800 x 600 screen, smaller than the larger
  // screen this test stands for, so it is restored into a window of that size instead.
  QSettings().remove("view/presentation");

  MainWindow window;
  window.document().setRunning(false);
  window.resize(1280, 800);
  window.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&window));
  QTest::qWait(150);

  // The canvas keeps half the height, and the plots get what the window has beyond it, up to
  // the height a first start gives them: not the sliver they had.
  const QDockWidget* plots = plotDock(window);
  ASSERT_NE(plots, nullptr);
  const int canvas = window.canvas()->height();
  const int spare = canvas + plots->height() - window.height() / 2;
  RecordProperty("plot_height", plots->height());
  RecordProperty("canvas_height", canvas);
  EXPECT_GE(canvas, window.height() / 2 - 3);
  EXPECT_GE(plots->height(), std::min(kPlotHeight, spare) - 3)
      << "plots " << plots->height() << ", canvas " << canvas;

  // Each plot: its value-axis title whole along the axis, its legend there if it has room.
  PlotPanel* panel = window.plotPanel();
  for (PlotKind kind : {PlotKind::JointPositions, PlotKind::JointRates, PlotKind::Velocity}) {
    panel->showPlot(kind);
    QTest::qWait(120);
    const QCustomPlot* plot = panel->plot(kind);
    const QCPAxis* axis = plot->yAxis;
    EXPECT_FALSE(axis->label().isEmpty());
    EXPECT_LE(QFontMetrics(axis->labelFont()).horizontalAdvance(axis->label()),
              plot->axisRect()->height())
        << axis->label().toStdString();
    ASSERT_GE(plot->height(), plot->legend->minimumOuterSizeHint().height() + 16)
        << "a plot " << plot->height() << " px high has room for its legend";
    EXPECT_TRUE(plot->legend->visible()) << "plot " << static_cast<int>(kind);
  }
  window.setPresentation(false);
  QSettings().remove("window");
  QSettings().remove("view");
}

}  // namespace
}  // namespace redlab::gui
