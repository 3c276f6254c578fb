// One frame of the desktop app, piece by piece, for a worst case: a 20-link arm with
// 10 obstacles guarding every link, under configuration control with joint-limit and obstacle
// avoidance. Qt runs on the offscreen platform, whose raster engine is the one Xvfb uses.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>

#include <cmath>
#include <cstdlib>

#include <qcustomplot.h>

#include "canvas/arm_canvas.h"
#include "canvas/canvas_painter.h"
#include "document/scene_document.h"
#include "plots/plot_panel.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/scenario/scenario.h"
#include "sample_scenes.h"

namespace redlab::gui {
namespace {

// The document cycles its target between two points so that the arm keeps moving.
void loadBusyScene(SceneDocument& document) {
  const QString problem = document.loadScenario(samples::twentyLinksTenObstacles());
  if (!problem.isEmpty())
    std::abort();
  document.setRunning(false);
}

void nudgeTarget(SceneDocument& document, int frame) {
  document.setTarget(samples::circlingTarget(frame));
}

// Solver step (kinematics, 2 tasks, configuration control, Euler) + Box2D check of 20 links x
// 10 obstacles + trace update: the document's whole share of a live frame.
void BM_DocumentLiveFrame(benchmark::State& state) {
  SceneDocument document;
  loadBusyScene(document);
  int frame = 0;
  for (auto _ : state) {
    nudgeTarget(document, frame++);
    document.step();
    benchmark::DoNotOptimize(document.posture().data());
  }
  state.counters["solver_us"] = document.timing().solverMicros;
  state.counters["box2d_us"] = document.timing().collisionMicros;
}
BENCHMARK(BM_DocumentLiveFrame)->Unit(benchmark::kMicrosecond);

// The canvas painted into an image the size of the window's canvas (1150 x 640 px).
void BM_CanvasPaint(benchmark::State& state) {
  SceneDocument document;
  loadBusyScene(document);
  ArmCanvas canvas(document);
  canvas.resize(1150, 640);
  QImage image(canvas.size(), QImage::Format_ARGB32_Premultiplied);
  for (int k = 0; k < 60; ++k)
    document.step();
  for (auto _ : state) {
    canvas.render(&image);
    benchmark::DoNotOptimize(image.constBits());
  }
}
BENCHMARK(BM_CanvasPaint)->Unit(benchmark::kMillisecond);

// Each layer of the canvas alone, to see where a slow paint goes.
void BM_CanvasLayer(benchmark::State& state) {
  SceneDocument document;
  loadBusyScene(document);
  for (int k = 0; k < 60; ++k)
    document.step();
  ViewTransform view;
  view.fit(Eigen::Vector2d(-0.5, -0.6), Eigen::Vector2d(2.0, 1.8), QSizeF(1150, 640));
  QImage image(1150, 640, QImage::Format_ARGB32_Premultiplied);
  const int layer = static_cast<int>(state.range(0));
  for (auto _ : state) {
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    CanvasPainter layers(painter, view, document, style::sizes(false), image.size());
    switch (layer) {
      case 0:
        layers.drawGrid();
        break;
      case 1:
        layers.drawObstacles();
        break;
      case 2:
        layers.drawPaths();
        break;
      case 3:
        layers.drawLimitGauges({});
        break;
      case 4:
        layers.drawArm();
        break;
      case 5:
        layers.drawCriticalPoints();
        break;
      case 6:
        layers.drawJointRates();
        break;
      default:
        layers.drawLegend();
        break;
    }
  }
  static const char* names[] = {"grid", "obstacles",       "paths",       "limit gauges",
                                "arm",  "critical points", "joint rates", "legend"};
  state.SetLabel(names[std::min(layer, 7)]);
}
BENCHMARK(BM_CanvasLayer)->DenseRange(0, 7)->Unit(benchmark::kMicrosecond);

// The visible plot (joint positions, 20 graphs over a 10 s window) refreshed and repainted.
void BM_PlotRefresh(benchmark::State& state) {
  SceneDocument document;
  loadBusyScene(document);
  PlotPanel plots(document);
  plots.resize(1400, 260);
  for (int k = 0; k < 600; ++k)
    document.step();  // a full 10 s trace
  QImage image(plots.size(), QImage::Format_ARGB32_Premultiplied);
  for (auto _ : state) {
    document.step();
    plots.refreshNow();
    plots.render(&image);
    benchmark::DoNotOptimize(image.constBits());
  }
}
BENCHMARK(BM_PlotRefresh)->Unit(benchmark::kMillisecond);

// A whole frame as the app does it at 60 Hz: the document step, the canvas repaint and the
// plot repaint (replots are coalesced to 30 Hz, so every frame is charged with a full replot:
// an upper bound).
void BM_WholeFrame(benchmark::State& state) {
  SceneDocument document;
  loadBusyScene(document);
  ArmCanvas canvas(document);
  canvas.resize(1150, 640);
  PlotPanel plots(document);
  plots.resize(1400, 260);
  QImage canvasImage(canvas.size(), QImage::Format_ARGB32_Premultiplied);
  QImage plotImage(plots.size(), QImage::Format_ARGB32_Premultiplied);
  for (int k = 0; k < 600; ++k)
    document.step();
  int frame = 0;
  for (auto _ : state) {
    nudgeTarget(document, frame++);
    document.step();
    canvas.render(&canvasImage);
    plots.refreshNow();
    plots.render(&plotImage);
    benchmark::DoNotOptimize(canvasImage.constBits());
    benchmark::DoNotOptimize(plotImage.constBits());
  }
}
BENCHMARK(BM_WholeFrame)->Unit(benchmark::kMillisecond);

// Example 2.9 planned with N = 10^6 intervals and shown in trajectory mode: the case where
// drawing every sample of the run made a frame take 670 ms.
constexpr int kLongRunIntervals = 1000000;

void planLongRun(SceneDocument& document) {
  Scenario scenario = loadScenarioFile(findScenario("example-2.9"));
  scenario.plan.intervals = kLongRunIntervals;
  if (!document.loadScenario(scenario).isEmpty() ||
      !document.setMode(RunMode::Trajectory).isEmpty() || !document.planTrajectory().isEmpty())
    std::abort();
  // A plan this long runs on a worker thread and lands through the event loop.
  while (document.planning())
    QCoreApplication::processEvents(QEventLoop::AllEvents | QEventLoop::WaitForMoreEvents, 100);
  if (!document.trajectory())
    std::abort();
}

// Shows the panel at the window's plot size, so that its curves are decimated for the width
// they have on screen (a hidden plot has no layout, and so no width, yet).
void showLaidOut(PlotPanel& plots) {
  plots.resize(1400, 260);
  plots.show();
  QApplication::processEvents();
  plots.refreshNow();  // lays the visible plot out
  plots.refreshNow();  // and decimates every plot for that width
}

// One frame of playback of the long run: the cursor moves one step, the canvas repaints (arm,
// the path travelled and the path ahead) and the visible plot replots with its cursor line.
void BM_LongRunFrame(benchmark::State& state) {
  SceneDocument document;
  planLongRun(document);
  ArmCanvas canvas(document);
  canvas.resize(1150, 640);
  PlotPanel plots(document);
  showLaidOut(plots);
  QImage canvasImage(canvas.size(), QImage::Format_ARGB32_Premultiplied);
  QImage plotImage(plots.size(), QImage::Format_ARGB32_Premultiplied);
  const int steps = document.trajectory()->history.steps();
  int cursor = steps / 2;
  for (auto _ : state) {
    document.setCursor(cursor++ % steps);
    canvas.render(&canvasImage);
    plots.plot(PlotKind::JointPositions)->replot();
    plots.render(&plotImage);
    benchmark::DoNotOptimize(canvasImage.constBits());
    benchmark::DoNotOptimize(plotImage.constBits());
  }
  state.counters["steps"] = steps;
}
BENCHMARK(BM_LongRunFrame)->Unit(benchmark::kMillisecond);

// The frame's parts: the canvas's path layer alone (the travelled path and the path ahead,
// thinned from 10^6 points), and the visible plot's replot with the cursor moved.
void BM_LongRunPaths(benchmark::State& state) {
  SceneDocument document;
  planLongRun(document);
  ViewTransform view;
  view.fit(Eigen::Vector2d(-0.5, -0.5), Eigen::Vector2d(2.5, 2.0), QSizeF(1150, 640));
  QImage image(1150, 640, QImage::Format_ARGB32_Premultiplied);
  const int steps = document.trajectory()->history.steps();
  int cursor = steps / 2;
  CanvasPathCache cache;  // the canvas's own: thinned once, then reused while the cursor moves
  for (auto _ : state) {
    document.setCursor(cursor++ % steps);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing, true);
    CanvasPainter layers(painter, view, document, style::sizes(false), image.size(), &cache);
    layers.drawPaths();
  }
}
BENCHMARK(BM_LongRunPaths)->Unit(benchmark::kMillisecond);

void BM_LongRunPlotReplot(benchmark::State& state) {
  SceneDocument document;
  planLongRun(document);
  PlotPanel plots(document);
  showLaidOut(plots);
  QImage image(plots.size(), QImage::Format_ARGB32_Premultiplied);
  const int steps = document.trajectory()->history.steps();
  int cursor = steps / 2;
  for (auto _ : state) {
    document.setCursor(cursor++ % steps);
    plots.plot(PlotKind::JointPositions)->replot();
    plots.render(&image);
    benchmark::DoNotOptimize(image.constBits());
  }
}
BENCHMARK(BM_LongRunPlotReplot)->Unit(benchmark::kMillisecond);

// What a new plan, a resize or a zoom costs on top of a frame: every plot's data taken again
// from the long run's history.
void BM_LongRunPlotRefill(benchmark::State& state) {
  SceneDocument document;
  planLongRun(document);
  PlotPanel plots(document);
  showLaidOut(plots);
  for (auto _ : state)
    plots.refreshNow();
  int points = 0;
  for (int g = 0; g < plots.plot(PlotKind::JointPositions)->graphCount(); ++g)
    points = std::max(points, plots.plot(PlotKind::JointPositions)->graph(g)->dataCount());
  state.counters["points_per_graph"] = points;
}
BENCHMARK(BM_LongRunPlotRefill)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace redlab::gui

int main(int argc, char** argv) {
  if (std::getenv("QT_QPA_PLATFORM") == nullptr)
    setenv("QT_QPA_PLATFORM", "offscreen", 1);
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
