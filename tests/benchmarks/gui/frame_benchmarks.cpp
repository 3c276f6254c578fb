// One frame of the desktop app, piece by piece, for the worst case: a 20-link arm with
// 10 obstacles guarding every link, under configuration control with joint-limit and obstacle
// avoidance. Qt runs on the offscreen platform, whose raster engine is the one Xvfb uses.
#include <benchmark/benchmark.h>

#include <QApplication>
#include <QImage>
#include <QPainter>

#include <cmath>
#include <cstdlib>

#include <qcustomplot.h>

#include "arm_canvas.h"
#include "canvas_painter.h"
#include "plot_panel.h"
#include "redlab/kinematics.h"
#include "sample_scenes.h"
#include "scene_document.h"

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
