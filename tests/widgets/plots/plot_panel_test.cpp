// The plot panel against the scene document: the graphs must hold exactly the document's
// numbers (live trace or planned run), follow the arm's structure, coalesce their replots and
// export to files.
#include <gtest/gtest.h>

#include <QFileInfo>
#include <QImage>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <vector>

#include "canvas/canvas_style.h"
#include "document/scenario_library.h"
#include "document/scene_document.h"
#include "plots/plot_panel.h"
#include "redlab/kinematics/kinematics.h"

namespace redlab::gui {
namespace {

constexpr PlotKind kAllKinds[] = {PlotKind::JointPositions, PlotKind::JointRates,
                                  PlotKind::Position, PlotKind::Velocity, PlotKind::TrackingError};

void advanceFrames(SceneDocument& document, int frames) {
  for (int k = 0; k < frames; ++k)
    document.step();
}

// A four-revolute arm with orientation in the task space: one more joint than the book's
// arms and a third task coordinate, so that the panel has to grow both kinds of graphs.
Scenario fourJointScenario() {
  Scenario scenario;
  scenario.name = "four-r";
  scenario.title = "RRRR arm with orientation";
  for (int i = 0; i < 4; ++i)
    scenario.problem.model.joints.push_back(Joint{JointType::Revolute, 0.3, std::nullopt});
  scenario.problem.model.name = "RRRR";
  scenario.problem.space = TaskSpace::PositionOrientation;
  scenario.problem.settings.method = Method::DampedLeastSquares;
  scenario.plan.initialPosture = Eigen::Vector4d(0.2, 0.4, 0.3, -0.2);
  scenario.plan.target = forwardKinematics(scenario.problem.model, scenario.plan.initialPosture,
                                           TaskSpace::PositionOrientation);
  rebuildScenarioProblem(scenario);
  return scenario;
}

QStringList graphNames(const QCustomPlot* plot) {
  QStringList names;
  for (int g = 0; g < plot->graphCount(); ++g)
    names << plot->graph(g)->name();
  return names;
}

// The graphs drawn in ghost `index`'s style (the canvas's colour and dash), in plot order.
std::vector<const QCPGraph*> ghostGraphs(const QCustomPlot* plot, int index) {
  std::vector<const QCPGraph*> graphs;
  for (int g = 0; g < plot->graphCount(); ++g) {
    const QPen pen = plot->graph(g)->pen();
    if (pen.color() == style::ghostColour(index) && pen.style() == style::ghostLine(index))
      graphs.push_back(plot->graph(g));
  }
  return graphs;
}

// What the ghost graphs of `kind` hold at sample k of a run, in their order: the quantities of
// the scene's own graphs, without the planned rates (the same plan for every arm).
std::vector<double> runValues(PlotKind kind, const TrajectoryHistory& history, int k) {
  auto column = [](const TrajectoryHistory::ConstRows& m, int k) {
    return std::vector<double>(m.col(k).data(), m.col(k).data() + m.rows());
  };
  switch (kind) {
    case PlotKind::JointPositions:
      return column(history.q(), k);
    case PlotKind::JointRates:
      return column(history.jointRates(), k);
    case PlotKind::Position:
      return column(history.x(), k);
    case PlotKind::Velocity:
      return column(history.achievedVelocity(), k);
    case PlotKind::TrackingError: {
      const Eigen::Vector2d velocityError =
          history.achievedVelocity().col(k).head<2>() - history.plannedVelocity().col(k).head<2>();
      return {1e3 * history.pathDeviation(k), 1e3 * velocityError.norm()};
    }
  }
  return {};
}

// The same for one sample of a live trace.
std::vector<double> traceValues(PlotKind kind, const TraceSample& sample) {
  auto entries = [](const Eigen::VectorXd& v) {
    return std::vector<double>(v.data(), v.data() + v.size());
  };
  switch (kind) {
    case PlotKind::JointPositions:
      return entries(sample.q);
    case PlotKind::JointRates:
      return entries(sample.jointRates);
    case PlotKind::Position:
      return entries(sample.x);
    case PlotKind::Velocity:
      return entries(sample.velocity);
    case PlotKind::TrackingError:
      return {1e3 * sample.trackingError};
  }
  return {};
}

// Checks that the ghost graphs of every plot hold exactly `samples` points, at `time(k)` with
// the values `values(kind, k)`.
template <typename Time, typename Values>
void expectGhostCurves(const PlotPanel& panel, int ghost, int samples, Time time, Values values) {
  for (PlotKind kind : kAllKinds) {
    SCOPED_TRACE(testing::Message() << "plot " << static_cast<int>(kind) << ", ghost " << ghost);
    const std::vector<const QCPGraph*> graphs = ghostGraphs(panel.plot(kind), ghost);
    ASSERT_EQ(graphs.size(), values(kind, 0).size()) << "one graph per quantity of the scene's";
    for (std::size_t g = 0; g < graphs.size(); ++g) {
      const QSharedPointer<QCPGraphDataContainer> data = graphs[g]->data();
      ASSERT_EQ(data->size(), samples) << "graph " << g;
      for (int k = 0; k < samples; ++k) {
        ASSERT_NEAR(data->at(k)->key, time(k), 1e-12) << "graph " << g << " sample " << k;
        ASSERT_NEAR(data->at(k)->value, values(kind, k)[g], 1e-12)
            << "graph " << g << " sample " << k;
      }
    }
  }
}

// The ghost graphs hold the whole of `history`, one point per step.
void expectRunCurves(const PlotPanel& panel, int ghost, const TrajectoryHistory& history) {
  expectGhostCurves(
      panel, ghost, history.steps(), [&](int k) { return history.time(k); },
      [&](PlotKind kind, int k) { return runValues(kind, history, k); });
}

// The ghost graphs hold the whole of `trace`, one point per sample.
void expectTraceCurves(const PlotPanel& panel, int ghost, const LiveTrace& trace) {
  expectGhostCurves(
      panel, ghost, static_cast<int>(trace.size()), [&](int k) { return trace[k].time; },
      [&](PlotKind kind, int k) { return traceValues(kind, trace[k]); });
}

// The number of graphs in a plot that are in its legend.
int legendEntries(const QCustomPlot* plot) {
  int entries = 0;
  for (int g = 0; g < plot->graphCount(); ++g)
    entries += plot->legend->hasItemWithPlottable(plot->graph(g)) ? 1 : 0;
  return entries;
}

TEST(PlotPanel, LivePlotsHoldTheDocumentsTrace) {
  SceneDocument document;
  PlotPanel panel(document);
  ASSERT_TRUE(document.setTaskEnabled(SceneTask::Obstacles, false).isEmpty());
  ASSERT_TRUE(document.setTarget(Eigen::Vector2d(0.7, 0.6)).isEmpty());
  constexpr int kFrames = 25;
  advanceFrames(document, kFrames);
  panel.refreshNow();

  const LiveTrace& trace = document.trace();
  ASSERT_EQ(static_cast<int>(trace.size()), kFrames);
  const QCustomPlot* q = panel.plot(PlotKind::JointPositions);
  ASSERT_EQ(q->graphCount(), document.model().dof());
  EXPECT_EQ(graphNames(q), QStringList({"q1 (m)", "q2 (rad)", "q3 (rad)"}));
  for (int g = 0; g < q->graphCount(); ++g) {
    const QSharedPointer<QCPGraphDataContainer> data = q->graph(g)->data();
    ASSERT_EQ(data->size(), kFrames) << "graph " << g;
    for (int k = 0; k < kFrames; ++k) {
      EXPECT_EQ(data->at(k)->key, trace[k].time);
      EXPECT_EQ(data->at(k)->value, trace[k].q[g]) << "graph " << g << " sample " << k;
    }
  }
  // The arm moved: the plot shows changing joint values, not a flat line.
  EXPECT_NE(q->graph(0)->data()->at(0)->value, q->graph(0)->data()->at(kFrames - 1)->value);

  const QCustomPlot* error = panel.plot(PlotKind::TrackingError);
  ASSERT_EQ(error->graphCount(), 1);
  ASSERT_EQ(error->graph(0)->data()->size(), kFrames);
  EXPECT_DOUBLE_EQ(error->graph(0)->data()->at(0)->value, 1e3 * trace[0].trackingError);
  EXPECT_TRUE(error->yAxis->label().contains("mm"));

  const QCustomPlot* velocity = panel.plot(PlotKind::Velocity);
  EXPECT_EQ(velocity->graphCount(), 2) << "achieved x-dot and y-dot, no planned one live";
  EXPECT_EQ(velocity->graph(1)->data()->at(kFrames - 1)->value, trace.back().velocity[1]);
  EXPECT_FALSE(panel.cursorLine(PlotKind::JointPositions)->visible());

  // The newest samples are at the right edge of the time axis.
  EXPECT_LE(q->xAxis->range().lower, trace.front().time);
  EXPECT_GE(q->xAxis->range().upper, trace.back().time);
}

TEST(PlotPanel, ReplotsAreCoalescedAndOnlyTheVisibleTabIsDrawn) {
  SceneDocument document;
  PlotPanel panel(document);
  panel.resize(900, 500);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  panel.showPlot(PlotKind::JointPositions);
  QTest::qWait(100);

  QSignalSpy shown(panel.plot(PlotKind::JointPositions), &QCustomPlot::afterReplot);
  QSignalSpy hidden(panel.plot(PlotKind::JointRates), &QCustomPlot::afterReplot);
  ASSERT_TRUE(document.setTarget(Eigen::Vector2d(0.7, 0.6)).isEmpty());
  advanceFrames(document, 100);
  EXPECT_EQ(shown.count(), 0) << "no synchronous replot per frame";
  QTest::qWait(4 * PlotPanel::kReplotIntervalMs);
  EXPECT_GE(shown.count(), 1);
  EXPECT_LE(shown.count(), 2) << "100 frames, one coalesced replot";
  EXPECT_EQ(hidden.count(), 0);
  EXPECT_EQ(panel.plot(PlotKind::JointPositions)->graph(0)->data()->size(),
            static_cast<int>(document.trace().size()));

  // Switching tabs draws the newly visible plot with the current data.
  panel.showPlot(PlotKind::JointRates);
  QTest::qWait(4 * PlotPanel::kReplotIntervalMs);
  EXPECT_GE(hidden.count(), 1);
  EXPECT_EQ(panel.plot(PlotKind::JointRates)->graph(0)->data()->size(),
            static_cast<int>(document.trace().size()));
}

TEST(PlotPanel, TrajectoryPlotsShowTheWholeRunWithTheCursor) {
  SceneDocument document;
  PlotPanel panel(document);
  ASSERT_TRUE(document.setTarget(Eigen::Vector2d(0.7, 0.6)).isEmpty());
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  ASSERT_TRUE(document.trajectory().has_value());
  panel.refreshNow();

  const TrajectoryResult& run = *document.trajectory();
  const TrajectoryHistory& history = run.history;
  for (PlotKind kind : kAllKinds) {
    const QCustomPlot* plot = panel.plot(kind);
    ASSERT_GT(plot->graphCount(), 0);
    for (int g = 0; g < plot->graphCount(); ++g)
      EXPECT_EQ(plot->graph(g)->data()->size(), run.size())
          << "plot " << static_cast<int>(kind) << " graph " << g;
    EXPECT_DOUBLE_EQ(plot->xAxis->range().upper, history.time(run.size() - 1));
  }
  const int middle = run.size() / 2;
  const QCustomPlot* q = panel.plot(PlotKind::JointPositions);
  EXPECT_EQ(q->graph(2)->data()->at(middle)->value, history.q()(2, middle));

  const QCustomPlot* velocity = panel.plot(PlotKind::Velocity);
  ASSERT_EQ(velocity->graphCount(), 4) << "achieved and planned x-dot, y-dot";
  EXPECT_EQ(velocity->graph(0)->data()->at(middle)->value, history.achievedVelocity()(0, middle));
  EXPECT_EQ(velocity->graph(2)->data()->at(middle)->value, history.plannedVelocity()(0, middle));
  EXPECT_EQ(velocity->graph(2)->pen().style(), Qt::DashLine);

  const QCustomPlot* error = panel.plot(PlotKind::TrackingError);
  ASSERT_EQ(error->graphCount(), 2) << "path deviation and velocity error";
  EXPECT_DOUBLE_EQ(error->graph(0)->data()->at(middle)->value, 1e3 * history.pathDeviation(middle));
  const Eigen::Vector2d velocityError = history.achievedVelocity().col(middle).head<2>() -
                                        history.plannedVelocity().col(middle).head<2>();
  EXPECT_NEAR(error->graph(1)->data()->at(middle)->value, 1e3 * velocityError.norm(), 1e-9);

  // The cursor line follows the document's cursor at once (no replot needed to move it).
  const int k = run.size() / 4;
  document.setCursor(k);
  for (PlotKind kind : kAllKinds) {
    const QCPItemStraightLine* line = panel.cursorLine(kind);
    EXPECT_TRUE(line->visible());
    EXPECT_DOUBLE_EQ(line->point1->coords().x(), history.time(k));
    EXPECT_DOUBLE_EQ(line->point2->coords().x(), history.time(k));
    EXPECT_NE(line->point1->coords().y(), line->point2->coords().y()) << "vertical";
  }

  // Back to live: the planned graphs and the cursor line go.
  ASSERT_TRUE(document.setMode(RunMode::Live).isEmpty());
  panel.refreshNow();
  EXPECT_EQ(velocity->graphCount(), 2);
  EXPECT_EQ(error->graphCount(), 1);
  EXPECT_FALSE(panel.cursorLine(PlotKind::Velocity)->visible());
}

TEST(PlotPanel, GraphsFollowTheArmWhenAnotherScenarioIsLoaded) {
  SceneDocument document;
  PlotPanel panel(document);
  ASSERT_TRUE(document.loadScenario(readScenario(":/scenarios/problem-2.7.json")).isEmpty());
  const QCustomPlot* q = panel.plot(PlotKind::JointPositions);
  const QCustomPlot* rates = panel.plot(PlotKind::JointRates);
  const QCustomPlot* position = panel.plot(PlotKind::Position);
  EXPECT_EQ(graphNames(q), QStringList({"q1 (rad)", "q2 (rad)", "q3 (m)"})) << "RRP";
  EXPECT_EQ(rates->graphCount(), 3);
  EXPECT_TRUE(rates->graph(2)->name().endsWith("(m/s)"));
  EXPECT_EQ(position->graphCount(), 2);

  ASSERT_TRUE(document.loadScenario(fourJointScenario()).isEmpty());
  // A scene with a trajectory opens on its run; the live trace is what these plots show live.
  ASSERT_TRUE(document.setMode(RunMode::Live).isEmpty());
  EXPECT_EQ(q->graphCount(), 4);
  EXPECT_EQ(rates->graphCount(), 4);
  EXPECT_EQ(graphNames(position), QStringList({"x (m)", "y (m)", "\u03c6 (rad)"}));
  EXPECT_TRUE(position->yAxis->label().contains("rad"));
  advanceFrames(document, 5);
  panel.refreshNow();
  for (int g = 0; g < q->graphCount(); ++g)
    EXPECT_EQ(q->graph(g)->data()->size(), 5);
  EXPECT_EQ(position->graph(2)->data()->at(4)->value, document.trace()[4].x[2]);

  ASSERT_TRUE(document.loadScenario(readScenario(":/scenarios/example-2.9.json")).isEmpty());
  EXPECT_EQ(q->graphCount(), 3);
  EXPECT_EQ(position->graphCount(), 2);
  ASSERT_TRUE(document.setMode(RunMode::Live).isEmpty());
  panel.refreshNow();
  EXPECT_EQ(q->graph(0)->data()->size(), 0) << "the new scene starts with an empty trace";
}

// Compare mode, trajectory: every plot overlays each ghost's own run on the scene's curves,
// in the ghost's canvas style, with one legend entry per ghost.
TEST(PlotPanel, CompareTrajectoryOverlaysEveryGhostsRun) {
  SceneDocument document;
  PlotPanel panel(document);
  ASSERT_TRUE(document.loadScenario(readScenario(":/scenarios/compare-pinv-dls.json")).isEmpty());
  ASSERT_EQ(document.ghosts().size(), 2u);
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  panel.refreshNow();

  const TrajectoryHistory& own = document.trajectory()->history;
  // The scene's graphs are those of a scene without ghosts: 3 q, 3 q-dot, 2 x, 2 + 2 x-dot, 2.
  const int ownGraphs[] = {3, 3, 2, 4, 2};
  for (int ghost = 0; ghost < 2; ++ghost) {
    ASSERT_TRUE(document.ghosts()[ghost].run.has_value());
    const TrajectoryHistory& history = document.ghosts()[ghost].run->history;
    ASSERT_EQ(history.steps(), own.steps());
    expectRunCurves(panel, ghost, history);
  }
  for (PlotKind kind : kAllKinds) {
    const QCustomPlot* plot = panel.plot(kind);
    const int own = ownGraphs[static_cast<int>(kind)];
    const int perGhost = static_cast<int>(ghostGraphs(plot, 0).size());
    EXPECT_EQ(plot->graphCount(), own + 2 * perGhost);
    EXPECT_EQ(legendEntries(plot), own + 2) << "one legend entry per ghost";
    EXPECT_EQ(ghostGraphs(plot, 0).front()->name(), "DLS lambda 0.1");
    EXPECT_EQ(ghostGraphs(plot, 1).front()->name(), "DLS lambda 0.3");
  }
  // The overlaid curves are the ghosts' own: near the singularity pinv's q-dot spikes, DLS's not.
  auto largest = [](const std::vector<const QCPGraph*>& graphs) {
    double largest = 0.0;
    for (const QCPGraph* graph : graphs)
      for (const QCPGraphData& point : *graph->data())
        largest = std::max(largest, std::abs(point.value));
    return largest;
  };
  const QCustomPlot* rates = panel.plot(PlotKind::JointRates);
  const std::vector<const QCPGraph*> ownRates = {rates->graph(0), rates->graph(1), rates->graph(2)};
  EXPECT_GT(largest(ownRates), 2.0 * largest(ghostGraphs(rates, 0)));
  // The scene's own graphs still hold the scene's run.
  EXPECT_EQ(panel.plot(PlotKind::JointPositions)->graph(1)->data()->at(own.steps() / 2)->value,
            own.q()(1, own.steps() / 2));
}

// Compare mode, live: every ghost records a trace on the scene's clock, which its graphs show;
// the window is kTraceSeconds for every arm, and a reset empties every trace.
TEST(PlotPanel, CompareLiveOverlaysEveryGhostsTrace) {
  SceneDocument document;
  PlotPanel panel(document);
  ASSERT_TRUE(document.loadScenario(readScenario(":/scenarios/compare-pinv-dls.json")).isEmpty());
  // The comparison opens on its runs; live mode starts every arm again from the live posture.
  ASSERT_EQ(document.mode(), RunMode::Trajectory);
  ASSERT_TRUE(document.setMode(RunMode::Live).isEmpty());
  constexpr int kFrames = 40;
  advanceFrames(document, kFrames);
  panel.refreshNow();
  for (int ghost = 0; ghost < 2; ++ghost) {
    const LiveTrace& trace = document.ghosts()[ghost].trace;
    ASSERT_EQ(static_cast<int>(trace.size()), kFrames);
    EXPECT_EQ(trace.back().time, document.trace().back().time);
    expectTraceCurves(panel, ghost, trace);
  }
  // The ghost moved on its own: its q differs from the scene's arm, which is pinv.
  EXPECT_NE(document.ghosts()[0].trace.back().q, document.trace().back().q);

  // Past kTraceSeconds every arm keeps the same window.
  const int frames = static_cast<int>(1.5 * SceneDocument::kTraceSeconds * 60.0);
  advanceFrames(document, frames);
  panel.refreshNow();
  const LiveTrace& trace = document.ghosts()[1].trace;
  EXPECT_EQ(trace.size(), document.trace().size());
  EXPECT_GE(trace.front().time, document.liveTime() - SceneDocument::kTraceSeconds);
  EXPECT_LT(static_cast<int>(trace.size()), kFrames + frames);
  expectTraceCurves(panel, 1, trace);

  document.reset();
  panel.refreshNow();
  EXPECT_TRUE(document.ghosts()[0].trace.empty());
  EXPECT_EQ(ghostGraphs(panel.plot(PlotKind::JointPositions), 0).front()->data()->size(), 0);
}

// Removing a variant removes its graphs; the ghost behind it takes its place and style, as on
// the canvas, with its own curves.
TEST(PlotPanel, RemovingAVariantRemovesItsGraphs) {
  SceneDocument document;
  PlotPanel panel(document);
  ASSERT_TRUE(document.loadScenario(readScenario(":/scenarios/compare-pinv-dls.json")).isEmpty());
  ASSERT_TRUE(document.setMode(RunMode::Live).isEmpty());  // it opened on its runs
  advanceFrames(document, 10);
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  panel.refreshNow();
  const QCustomPlot* q = panel.plot(PlotKind::JointPositions);
  ASSERT_EQ(q->graphCount(), 9);

  ASSERT_TRUE(document.removeVariant(0).isEmpty());
  panel.refreshNow();
  ASSERT_EQ(document.ghosts().size(), 1u);
  EXPECT_EQ(q->graphCount(), 6);
  EXPECT_TRUE(ghostGraphs(q, 1).empty());
  ASSERT_EQ(ghostGraphs(q, 0).size(), 3u);
  EXPECT_EQ(ghostGraphs(q, 0).front()->name(), "DLS lambda 0.3");
  EXPECT_FALSE(graphNames(q).join("|").contains("0.1"));
  const TrajectoryHistory& history = document.ghosts()[0].run->history;
  expectRunCurves(panel, 0, history);

  // Live, the remaining ghost shows the trace it recorded before the removal, in its new place.
  ASSERT_TRUE(document.setMode(RunMode::Live).isEmpty());
  panel.refreshNow();
  const LiveTrace& trace = document.ghosts()[0].trace;
  ASSERT_EQ(trace.size(), 10u);
  expectTraceCurves(panel, 0, trace);

  // Without variants only the scene's graphs are left.
  ASSERT_TRUE(document.removeVariant(0).isEmpty());
  panel.refreshNow();
  for (PlotKind kind : kAllKinds)
    EXPECT_TRUE(ghostGraphs(panel.plot(kind), 0).empty());
  EXPECT_EQ(q->graphCount(), 3);
  EXPECT_EQ(legendEntries(q), 3);
}

TEST(PlotPanel, ExportsPngAndPdfAndRefusesAPathItCannotWrite) {
  SceneDocument document;
  PlotPanel panel(document);
  ASSERT_TRUE(document.setTarget(Eigen::Vector2d(0.7, 0.6)).isEmpty());
  advanceFrames(document, 30);
  QTemporaryDir directory;
  ASSERT_TRUE(directory.isValid());

  const QString png = directory.filePath("joint-positions.png");
  EXPECT_EQ(panel.exportPlot(PlotKind::JointPositions, png), QString());
  EXPECT_GT(QFileInfo(png).size(), 0);
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_GT(image.width(), 100);

  const QString pdf = directory.filePath("tracking-error.pdf");
  EXPECT_EQ(panel.exportPlot(PlotKind::TrackingError, pdf), QString());
  EXPECT_GT(QFileInfo(pdf).size(), 0);

  const QString unwritable = directory.filePath("no-such-folder/q.png");
  const QString problem = panel.exportPlot(PlotKind::JointPositions, unwritable);
  EXPECT_TRUE(problem.contains(unwritable)) << problem.toStdString();
  EXPECT_FALSE(QFileInfo::exists(unwritable));

  const QString wrongSuffix = directory.filePath("q.txt");
  EXPECT_TRUE(panel.exportPlot(PlotKind::JointPositions, wrongSuffix).contains(wrongSuffix));
}

// On screen the panel is a strip under the canvas (1496 x 169 at 1500 px);
// its export is a slide, laid out at that shape, with text that reads at the back of a room.
TEST(PlotPanel, ExportsAPngOfASlidesShapeWhateverThePanelsShape) {
  SceneDocument document;
  PlotPanel panel(document);
  panel.resize(1496, 169);
  panel.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&panel));
  ASSERT_TRUE(document.setTarget(Eigen::Vector2d(0.7, 0.6)).isEmpty());
  advanceFrames(document, 30);
  panel.showPlot(PlotKind::JointRates);
  const QCustomPlot* plot = panel.plot(PlotKind::JointRates);
  const QSize onScreen = plot->size();
  QTemporaryDir directory;
  ASSERT_TRUE(directory.isValid());
  const QString png = directory.filePath("joint-rates.png");
  ASSERT_EQ(panel.exportPlot(PlotKind::JointRates, png), QString());
  const QImage image(png);
  ASSERT_FALSE(image.isNull());
  EXPECT_EQ(image.size(), QSize(1600, 900));
  EXPECT_EQ(image.size(), QSize(PlotPanel::kExportWidth, PlotPanel::kExportHeight));
  // The plot fills the slide: the time axis's label is drawn in its bottom tenth.
  int inked = 0;
  for (int y = image.height() * 9 / 10; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x)
      if (qGray(image.pixel(x, y)) < 128)
        ++inked;
  EXPECT_GT(inked, 50);
  // Text at least 14 px high on the slide: the tick labels, the smallest text, drawn scaled.
  const int tickPixels = QFontInfo(plot->xAxis->tickLabelFont()).pixelSize();
  EXPECT_GE(tickPixels * PlotPanel::kExportScale, 14.0) << tickPixels;
  // The plot on screen keeps its shape.
  EXPECT_EQ(plot->size(), onScreen);
}

}  // namespace
}  // namespace redlab::gui
