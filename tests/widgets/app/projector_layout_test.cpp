// The window at a projector's sizes, in normal and presentation (F5) mode: it keeps the size it
// is given, the canvas gets at least half of it, the status line stays inside, every side-panel
// tab shows without scroll arrows, and nothing is cut: not the panels' texts and buttons, the
// plots' axis titles, the compare table's status or a banner on the canvas, and the canvas's
// legend leaves most of the canvas to the scene.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAbstractScrollArea>
#include <QApplication>
#include <QComboBox>
#include <QHeaderView>
#include <QLabel>
#include <QScrollArea>
#include <QScrollBar>
#include <QStatusBar>
#include <QStyleOptionComboBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QTest>

#include <qcustomplot.h>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_layout.h"
#include "canvas/canvas_legend.h"
#include "canvas/canvas_painter.h"
#include "canvas/canvas_style.h"
#include "document/scene_document.h"
#include "main_window.h"
#include "panels/arm_editor_panel.h"
#include "panels/compare_panel.h"
#include "panels/lesson_panel.h"
#include "panels/run_controls.h"
#include "panels/solver_panel.h"
#include "plots/plot_panel.h"
#include "plots/plot_style.h"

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
  // No scroll arrows: the bar is as wide as its tabs need.
  const QTabBar* tabs = side->tabBar();
  const QRect last = tabs->tabRect(tabs->count() - 1);
  EXPECT_LE(last.right(), tabs->width()) << "tab bar " << tabs->width() << " px";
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

// A widget shows whole: as wide as its text asks, inside the window.
void expectWhole(MainWindow& window, const QWidget* widget, const std::string& what) {
  ASSERT_NE(widget, nullptr) << what;
  EXPECT_GE(widget->width(), widget->sizeHint().width()) << what;
  const QRect inWindow(widget->mapTo(&window, QPoint(0, 0)), widget->size());
  EXPECT_TRUE(window.rect().contains(inWindow)) << what;
}

// The Solver tab's method, the lesson's "Back to this step" and the run's time show whole.
TEST_P(ProjectorLayout, TheSidePanelAndTheRunControlsAreNotCut) {
  const ProjectorCase screen = GetParam();
  MainWindow window;
  ASSERT_NO_FATAL_FAILURE(showOnScreen(window, screen));
  QTest::qWait(50);  // the docks are balanced once the layouts have followed the new size
  QTabWidget* side = sidePanel(window);
  ASSERT_NE(side, nullptr);
  // The Solver tab's method, whole, in sight without scrolling (it read "Configuration co").
  QWidget* solverPage = window.solverPanel()->parentWidget()->parentWidget();  // its scroll
  side->setCurrentWidget(solverPage);
  QTest::qWait(30);
  const auto* solver = qobject_cast<const QScrollArea*>(solverPage);
  ASSERT_NE(solver, nullptr);
  const auto* method = solver->widget()->findChild<QComboBox*>();
  ASSERT_NE(method, nullptr);
  QStyleOptionComboBox option;
  option.initFrom(method);
  const int textRoom =
      method->style()
          ->subControlRect(QStyle::CC_ComboBox, &option, QStyle::SC_ComboBoxEditField, method)
          .width();
  EXPECT_GE(textRoom, method->fontMetrics().horizontalAdvance(method->currentText()))
      << method->currentText().toStdString();
  const QRect methodInView(method->mapTo(solver->viewport(), QPoint(0, 0)), method->size());
  EXPECT_TRUE(solver->viewport()->rect().contains(methodInView))
      << "the method box ends at " << methodInView.right() << ", the view at "
      << solver->viewport()->width();
  // A lesson: its tab and the run's time (it plans the scene's trajectory).
  ASSERT_TRUE(window.openScenario(":/scenarios/compare-pinv-dls.json").isEmpty());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !window.document().planning(); }, 10000));
  side->setCurrentWidget(window.lessonPanel());
  QTest::qWait(30);
  expectWhole(window, window.lessonPanel()->restoreButton(), "Back to this step");
  const QLabel* time = nullptr;
  for (const QLabel* label : window.runControls()->findChildren<QLabel*>())
    if (label->text().startsWith("t = "))
      time = label;
  expectWhole(window, time, "the run's time");
  window.setPresentation(false);  // the application font is shared with the next test
}

// The legend leaves at least 85 % of the canvas to the scene, in every mode.
TEST_P(ProjectorLayout, TheCanvasLegendCoversAtMostAShareOfTheCanvas) {
  const ProjectorCase screen = GetParam();
  MainWindow window;
  ASSERT_NO_FATAL_FAILURE(showOnScreen(window, screen));
  QTest::qWait(50);
  ArmCanvas* canvas = window.canvas();
  for (RunMode mode : {RunMode::Live, RunMode::Rates}) {
    ASSERT_TRUE(window.document().setMode(mode).isEmpty());
    QTest::qWait(20);
    const QRectF legend = canvas->legendRect();
    const double share = legend.width() * legend.height() / (canvas->width() * canvas->height());
    RecordProperty("legend_share", QString::number(share, 'f', 3).toStdString());
    EXPECT_LE(share, kLegendAreaShare) << "legend " << legend.width() << " x " << legend.height()
                                       << " on " << canvas->width() << " x " << canvas->height();
    // Still a legend: these canvases have room for one.
    EXPECT_FALSE(legend.isEmpty());
    EXPECT_TRUE(QRectF(canvas->rect()).contains(legend));
  }
  window.setPresentation(false);
}

// Every plot's value-axis title shows whole along its axis (smaller or without units if it
// must), and the legend shows where the plot has room for it.
TEST_P(ProjectorLayout, ThePlotsAxisTitlesAreWhole) {
  const ProjectorCase screen = GetParam();
  MainWindow window;
  ASSERT_NO_FATAL_FAILURE(showOnScreen(window, screen));
  // An arm with prismatic and revolute joints: the longest titles ("q (m, rad)").
  ASSERT_TRUE(window.newScene("PRR").isEmpty());
  PlotPanel* plots = window.plotPanel();
  for (PlotKind kind : {PlotKind::JointPositions, PlotKind::JointRates, PlotKind::Position,
                        PlotKind::Velocity, PlotKind::TrackingError}) {
    plots->showPlot(kind);
    QTest::qWait(150);  // the panel's replot, and one more where the fit changed the plot
    const QCustomPlot* plot = plots->plot(kind);
    const QCPAxis* axis = plot->yAxis;
    const std::string label = axis->label().toStdString();
    EXPECT_LE(QFontMetrics(axis->labelFont()).horizontalAdvance(axis->label()),
              plot->axisRect()->height())
        << label << " along " << plot->axisRect()->height() << " px";
    // No title only where not even the bare quantity fits in the smallest size.
    if (axis->label().isEmpty()) {
      QFont smallest = axis->labelFont();
      smallest.setPointSize(kSmallestTitlePoints);
      EXPECT_GT(QFontMetrics(smallest).horizontalAdvance(withoutUnits(axisTitle(axis))),
                plot->axisRect()->height())
          << "plot " << static_cast<int>(kind) << ", " << plot->height() << " px high";
    }
    EXPECT_EQ(plot->legend->visible(),
              plot->height() >= plot->legend->minimumOuterSizeHint().height() + 16)
        << label;
  }
  window.setPresentation(false);
}

// The compare table's status shows whole without scrolling, beside the arm's name.
TEST_P(ProjectorLayout, TheCompareStatusIsReadable) {
  const ProjectorCase screen = GetParam();
  MainWindow window;
  ASSERT_NO_FATAL_FAILURE(showOnScreen(window, screen));
  // The scene's own method and a variant beside it.
  ASSERT_TRUE(window.document().addVariant(QString()).isEmpty());
  ComparePanel* compare = window.comparePanel();
  compare->refresh();
  QTest::qWait(50);
  const QTableWidget* table = compare->table();
  ASSERT_GE(table->rowCount(), 2);
  const QHeaderView* header = table->horizontalHeader();
  const int column = ComparePanel::kStatusColumn;
  EXPECT_GE(header->sectionViewportPosition(column), 0);
  EXPECT_LE(header->sectionViewportPosition(column) + header->sectionSize(column),
            table->viewport()->width());
  const QFontMetrics metrics(table->font());
  for (int row = 0; row < table->rowCount(); ++row)
    EXPECT_GE(header->sectionSize(column),
              metrics.horizontalAdvance(table->item(row, column)->text()))
        << table->item(row, column)->text().toStdString();
  window.setPresentation(false);
}

// A long refusal on the canvas wraps inside the canvas, every line of it shown.
TEST_P(ProjectorLayout, ABannerWrapsInsideTheCanvas) {
  const ProjectorCase screen = GetParam();
  MainWindow window;
  ASSERT_NO_FATAL_FAILURE(showOnScreen(window, screen));
  QTest::qWait(50);
  ArmCanvas* canvas = window.canvas();
  const QString text =
      "Refused: obstacle 2: the radius must be between 0.01 m and 1 m, and the obstacle's body "
      "(body_radius) no larger than its surface of influence r_o; the obstacle was left as it "
      "was, and the run goes on with the scene unchanged until the radius is corrected";
  canvas->showBanner(text);
  const QRectF box = canvas->bannerRect();
  ASSERT_FALSE(box.isEmpty());
  EXPECT_TRUE(QRectF(canvas->rect()).contains(box));
  const double pad = CanvasLayout::kBannerPadding;
  const QRectF inside = box.adjusted(pad, pad, -pad, -pad);
  const QFont font = CanvasPainter::canvasFont(canvas->font(), style::sizes(screen.presentation));
  const QRectF needed = QFontMetricsF(font).boundingRect(QRectF(0, 0, inside.width(), 1e6),
                                                         Qt::TextWordWrap | Qt::AlignLeft, text);
  EXPECT_LE(needed.height(), inside.height() + 1) << "the text needs " << needed.height();
  EXPECT_LE(needed.width(), inside.width() + 1);
  window.setPresentation(false);
}

INSTANTIATE_TEST_SUITE_P(Screens, ProjectorLayout,
                         ::testing::Values(ProjectorCase{1280, 800, false},
                                           ProjectorCase{1280, 800, true},
                                           ProjectorCase{1024, 700, false},
                                           ProjectorCase{1024, 700, true}),
                         caseName);

}  // namespace
}  // namespace redlab::gui
