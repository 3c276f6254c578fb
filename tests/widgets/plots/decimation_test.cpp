// Decimated drawing of long runs: the helper keeps every pixel column's extremes and no more
// than kPointsPerPixelColumn points per column; the plot panel draws a long run through it
// (a few thousand points, the run's global extremes among them) while its cursor readout still
// reads the history; the SVD panel's det(J_a) curve and the canvas path stay within their
// pixels too.
#include <gtest/gtest.h>

#include <QPointF>
#include <QTest>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <vector>

#include "document/scene_document.h"
#include "panels/svd_panel.h"
#include "plots/plot_panel.h"
#include "plots/plot_series.h"
#include "redlab/methods/jacobian_insight.h"
#include "redlab/motion/series_decimation.h"
#include "redlab/scenario/scenario.h"

namespace redlab::gui {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Waits for a plan on the worker thread to land; false if it takes more than a minute.
bool planned(const SceneDocument& document) {
  return QTest::qWaitFor([&] { return !document.planning(); }, 60000);
}

// A wiggly series with spikes: a sine with two frequencies and a spike every 997 samples, so
// that most columns have their extremes in their middle, not at their ends.
double wiggle(int k) {
  const double base = std::sin(0.001 * k) + 0.3 * std::sin(0.37 * k);
  return k % 997 == 500 ? base + 5.0 * ((k / 997) % 2 == 0 ? 1.0 : -1.0) : base;
}

struct ColumnExtremes {
  double min{std::numeric_limits<double>::infinity()};
  double max{-std::numeric_limits<double>::infinity()};
  int points{0};
};

// Per pixel column of `columns`, the extremes of the points (key, value) and how many there are.
std::map<int, ColumnExtremes> extremesPerColumn(const std::vector<double>& keys,
                                                const std::vector<double>& values,
                                                const PixelColumns& columns) {
  std::map<int, ColumnExtremes> out;
  const double perKey = columns.count / (columns.upper - columns.lower);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    if (!std::isfinite(keys[i]) || !std::isfinite(values[i]))
      continue;
    const int column = std::clamp(static_cast<int>(std::floor((keys[i] - columns.lower) * perKey)),
                                  0, columns.count - 1);
    ColumnExtremes& e = out[column];
    e.min = std::min(e.min, values[i]);
    e.max = std::max(e.max, values[i]);
    ++e.points;
  }
  return out;
}

TEST(SeriesDecimation, KeepsEveryColumnsMinAndMaxAndAtMostFourPointsPerColumn) {
  const int count = 200000;
  std::vector<double> keys(count);
  std::vector<double> values(count);
  for (int k = 0; k < count; ++k) {
    keys[k] = 0.01 * k;
    values[k] = wiggle(k);
  }
  const PixelColumns columns{keys.front(), keys.back(), 640};
  const DecimatedSeries decimated = decimateSeries(
      count, [&](int k) { return keys[k]; }, [&](int k) { return values[k]; }, columns);

  EXPECT_LE(decimated.size(), kPointsPerPixelColumn * columns.count);
  const std::map<int, ColumnExtremes> full = extremesPerColumn(keys, values, columns);
  const std::map<int, ColumnExtremes> kept =
      extremesPerColumn(decimated.keys, decimated.values, columns);
  ASSERT_EQ(kept.size(), full.size());
  for (const auto& [column, extremes] : full) {
    SCOPED_TRACE(column);
    EXPECT_EQ(kept.at(column).min, extremes.min);
    EXPECT_EQ(kept.at(column).max, extremes.max);
    EXPECT_LE(kept.at(column).points, kPointsPerPixelColumn);
  }
  // The first and the last sample stay, so that the curve starts and ends where it did.
  EXPECT_EQ(decimated.keys.front(), keys.front());
  EXPECT_EQ(decimated.values.back(), values.back());
  EXPECT_TRUE(std::is_sorted(decimated.keys.begin(), decimated.keys.end()));
}

TEST(SeriesDecimation, ReturnsEveryPointOfAShortSeriesUnchanged) {
  const int count = 1000;
  const DecimatedSeries decimated = decimateSeries(
      count, [](int k) { return 0.5 * k; }, [](int k) { return wiggle(k); },
      PixelColumns{0.0, 0.5 * (count - 1), 400});
  ASSERT_EQ(decimated.size(), count);
  for (int k = 0; k < count; ++k) {
    EXPECT_EQ(decimated.keys[k], 0.5 * k);
    EXPECT_EQ(decimated.values[k], wiggle(k));
  }
}

TEST(SeriesDecimation, SkipsNonFiniteValues) {
  const auto value = [](int k) {
    return k % 10 == 3 ? kNaN : (k % 10 == 7 ? std::numeric_limits<double>::infinity() : 1.0 * k);
  };
  for (const int count : {500, 100000}) {
    SCOPED_TRACE(count);
    const DecimatedSeries decimated = decimateSeries(
        count, [](int k) { return 1.0 * k; }, value, PixelColumns{0.0, count - 1.0, 300});
    ASSERT_GT(decimated.size(), 0);
    for (int i = 0; i < decimated.size(); ++i) {
      EXPECT_TRUE(std::isfinite(decimated.values[i]));
      EXPECT_TRUE(std::isfinite(decimated.keys[i]));
    }
  }
}

TEST(SeriesDecimation, ZoomedInKeepsTheShownSamplesAndOneNeighbourEachSide) {
  const auto key = [](int k) { return 1.0 * k; };
  const auto [begin, end] = samplesOver(1000, key, 100.5, 200.0);
  EXPECT_EQ(begin, 100);  // the last sample before the range
  EXPECT_EQ(end, 202);    // one past the first sample after it
  const DecimatedSeries decimated = decimateSeries(
      1000, key, [](int k) { return wiggle(k); }, PixelColumns{100.5, 200.0, 50});
  EXPECT_EQ(decimated.keys.front(), 100.0);
  EXPECT_EQ(decimated.keys.back(), 201.0);
}

TEST(SeriesDecimation, SeriesSharingKeysDecimateAsEachAlone) {
  const int count = 50000;
  const auto key = [](int k) { return 0.001 * k; };
  const PixelColumns columns{0.0, 0.001 * (count - 1), 250};
  const std::vector<DecimatedSeries> both = decimateSeriesSharingKeys(
      count, 2, key,
      [](int k, double* v) {
        v[0] = wiggle(k);
        v[1] = -2.0 * wiggle(k + 17);
      },
      columns);
  const DecimatedSeries first = decimateSeries(
      count, key, [](int k) { return wiggle(k); }, columns);
  const DecimatedSeries second = decimateSeries(
      count, key, [](int k) { return -2.0 * wiggle(k + 17); }, columns);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[0].keys, first.keys);
  EXPECT_EQ(both[0].values, first.values);
  EXPECT_EQ(both[1].keys, second.keys);
  EXPECT_EQ(both[1].values, second.values);
}

TEST(ThinPolyline, DropsPointsWithinHalfAPixelAndKeepsTheLast) {
  // 10^5 points along a circle of 100 px: about 628 px of path, so at most ~1300 points at a
  // 0.5 px step, each at least that far from the one before.
  const int count = 100000;
  std::vector<int> samples;
  const std::vector<QPointF> kept = thinPolyline<QPointF>(
      0, count,
      [](int k) {
        const double angle = 6.283185307179586 * k / (count - 1);
        return QPointF(200.0 + 100.0 * std::cos(angle), 200.0 + 100.0 * std::sin(angle));
      },
      0.5, &samples);
  EXPECT_LE(kept.size(), 1300u);
  EXPECT_GE(kept.size(), 600u);
  ASSERT_EQ(samples.size(), kept.size());
  EXPECT_EQ(samples.front(), 0);
  EXPECT_EQ(samples.back(), count - 1);
  for (std::size_t i = 1; i + 1 < kept.size(); ++i) {
    const QPointF step = kept[i] - kept[i - 1];
    EXPECT_GE(std::hypot(step.x(), step.y()), 0.5);
  }
}

TEST(EvenlySpacedIndices, EveryIndexOfAShortRunAndTheEndsOfALongOne) {
  const std::vector<int> all = evenlySpacedIndices(5, 10);
  EXPECT_EQ(all, (std::vector<int>{0, 1, 2, 3, 4}));
  const std::vector<int> some = evenlySpacedIndices(1000001, 1000);
  ASSERT_EQ(some.size(), 1000u);
  EXPECT_EQ(some.front(), 0);
  EXPECT_EQ(some.back(), 1000000);
  EXPECT_TRUE(std::is_sorted(some.begin(), some.end()));
}

// Example 2.9 planned with N = 10^5: long enough to be decimated on any screen.
class LongRunTest : public ::testing::Test {
 protected:
  static constexpr int kIntervals = 100000;

  void SetUp() override {
    Scenario scenario = loadScenarioFile(findScenario("example-2.9"));
    scenario.plan.intervals = kIntervals;
    ASSERT_EQ(document_.loadScenario(scenario), QString());
    ASSERT_EQ(document_.setMode(RunMode::Trajectory), QString());
    ASSERT_EQ(document_.planTrajectory(), QString());
    // A long plan runs on a worker thread; its run arrives through the event loop.
    ASSERT_TRUE(planned(document_));
    ASSERT_TRUE(document_.trajectory().has_value());
    ASSERT_EQ(document_.trajectory()->history.steps(), kIntervals + 1);
  }
  const TrajectoryHistory& history() const { return document_.trajectory()->history; }

  SceneDocument document_;
};

TEST_F(LongRunTest, PlotHoldsAFewThousandPointsPerGraphWithTheRunsExtremes) {
  PlotPanel panel(document_);
  panel.resize(1400, 300);
  panel.show();
  panel.refreshNow();  // lays the plot out
  panel.refreshNow();  // and decimates for that width
  const QCustomPlot* plot = panel.plot(PlotKind::JointPositions);
  ASSERT_EQ(plot->graphCount(), history().dof());
  const int pixels =
      static_cast<int>(std::ceil(plot->axisRect()->width() * plot->devicePixelRatioF()));
  for (int j = 0; j < history().dof(); ++j) {
    SCOPED_TRACE(j);
    const QCPGraph* graph = plot->graph(j);
    EXPECT_LE(graph->dataCount(), kPointsPerPixelColumn * std::max(pixels, 200));
    EXPECT_LT(graph->dataCount(), 8000);
    double low = std::numeric_limits<double>::infinity();
    double high = -low;
    for (auto it = graph->data()->constBegin(); it != graph->data()->constEnd(); ++it) {
      low = std::min(low, it->value);
      high = std::max(high, it->value);
    }
    EXPECT_EQ(low, history().q().row(j).minCoeff());
    EXPECT_EQ(high, history().q().row(j).maxCoeff());
    // The curve spans the whole run.
    EXPECT_EQ(graph->data()->constBegin()->key, history().time(0));
    EXPECT_EQ((graph->data()->constEnd() - 1)->key, history().time(history().steps() - 1));
  }
}

TEST_F(LongRunTest, CursorReadoutAndLineReadTheHistoryNotTheDrawnPoints) {
  PlotPanel panel(document_);
  panel.resize(1400, 300);
  panel.show();
  panel.refreshNow();
  // A cursor between two points the decimated curve keeps, most likely: an odd step.
  const int cursor = 37777;
  document_.setCursor(cursor);
  for (int j = 0; j < history().dof(); ++j)
    EXPECT_EQ(panel.cursorValue(PlotKind::JointPositions, j), history().q()(j, cursor));
  for (int r = 0; r < 2; ++r)
    EXPECT_EQ(panel.cursorValue(PlotKind::Position, r), history().x()(r, cursor));
  EXPECT_EQ(panel.cursorLine(PlotKind::JointRates)->point1->coords().x(), history().time(cursor));
  EXPECT_TRUE(std::isnan(panel.cursorValue(PlotKind::JointPositions, 99)));
}

TEST_F(LongRunTest, ZoomingInDecimatesTheShownRangeAgain) {
  PlotPanel panel(document_);
  panel.resize(1400, 300);
  panel.show();
  panel.refreshNow();
  panel.refreshNow();
  QCustomPlot* plot = panel.plot(PlotKind::JointPositions);
  // 2 % of the run: about 2000 samples, fewer than the plot has pixel columns times four.
  const double t0 = history().time(40000);
  const double t1 = history().time(42000);
  plot->xAxis->setRange(t0, t1);  // as the mouse wheel does
  QTest::qWait(4 * PlotPanel::kReplotIntervalMs);
  int inside = 0;
  for (auto it = plot->graph(0)->data()->constBegin(); it != plot->graph(0)->data()->constEnd();
       ++it)
    if (it->key >= t0 && it->key <= t1)
      ++inside;
  // Every sample of the shown range is drawn now, none skipped; the zoom stays.
  EXPECT_EQ(inside, 2001);
  EXPECT_EQ(plot->xAxis->range().lower, t0);
  EXPECT_EQ(plot->xAxis->range().upper, t1);
}

TEST(SvdPanelLongRun, DeterminantCurveTakesAtMostFourPosturesPerPixel) {
  // Example 2.3 (the augmented method) planned as a run of 20000 steps.
  Scenario scenario = loadScenarioFile(findScenario("example-2.3"));
  scenario.plan.intervals = 20000;
  SceneDocument document;
  ASSERT_EQ(document.loadScenario(scenario), QString());
  ASSERT_EQ(document.setMode(RunMode::Trajectory), QString());
  ASSERT_EQ(document.planTrajectory(), QString());
  ASSERT_TRUE(planned(document));
  ASSERT_TRUE(document.trajectory().has_value());
  const TrajectoryHistory& history = document.trajectory()->history;
  ASSERT_EQ(history.steps(), 20001);
  SvdPanel panel(document);
  panel.resize(400, 700);
  panel.show();
  panel.refreshNow();
  const QCustomPlot* plot = panel.determinantPlot();
  ASSERT_TRUE(plot->isVisible());
  const int points = plot->graph(0)->dataCount();
  EXPECT_GT(points, 100);
  EXPECT_LE(points, SvdPanel::kDeterminantsPerPixel * std::max(plot->width(), 400));
  // The curve runs from the first step to the last, each point det(J_a) at its own posture.
  const auto first = plot->graph(0)->data()->constBegin();
  const auto last = plot->graph(0)->data()->constEnd() - 1;
  EXPECT_EQ(first->key, history.time(0));
  EXPECT_EQ(last->key, history.time(history.steps() - 1));
  const int lastStep = history.steps() - 1;
  EXPECT_DOUBLE_EQ(last->value,
                   augmentedDeterminant(document.scenario().problem, history.q().col(lastStep),
                                        document.obstacles()));
}

}  // namespace
}  // namespace redlab::gui
