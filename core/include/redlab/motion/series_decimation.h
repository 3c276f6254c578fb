#pragma once
/// \file
/// Long series cut down to what their pixels can show, as plotting tools do: a planned run of
/// 10^6 steps drawn on a plot 1300 pixels wide needs at most four points per pixel column (the
/// column's first, lowest, highest and last sample), and the polyline through those covers the
/// same pixels as the polyline through all of them. The same idea for a path on the canvas: a
/// point within half a pixel of the last one kept adds nothing to the picture.
///
/// Qt-free, so that the rules are tested without widgets; the plot panel, the canvas and the SVD
/// panel draw through them.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace redlab {

/// The most points a decimated series keeps per pixel column: the first, the lowest, the
/// highest and the last of the column, in key order.
inline constexpr int kPointsPerPixelColumn = 4;

/// A series as it is drawn: keys in the order they came, every key and value finite.
struct DecimatedSeries {
  std::vector<double> keys{};
  std::vector<double> values{};

  int size() const { return static_cast<int>(keys.size()); }
  void push(double key, double value) {
    keys.push_back(key);
    values.push_back(value);
  }
};

/// The key interval a series is drawn over, [lower, upper], and its width in pixel columns.
struct PixelColumns {
  double lower{0.0};
  double upper{1.0};
  int count{1};  ///< At least 1.
};

/// Takes the points of a series in key order and keeps, of each pixel column they fall into,
/// the first, the lowest, the highest and the last: the column's extremes are never lost, so the
/// curve looks the same at that width. Points with a non-finite key or value are skipped (a
/// failed step must not break the line or the axis range). Keys outside [lower, upper] count in
/// the first or the last column.
class ColumnDecimator {
 public:
  /// Appends the kept points to `out`, which must outlive the decimator.
  ColumnDecimator(const PixelColumns& columns, DecimatedSeries& out);

  void add(double key, double value) {
    if (!std::isfinite(key) || !std::isfinite(value))
      return;
    const int column = columnOf(key);
    if (column != column_) {
      flush();
      column_ = column;
      first_ = min_ = max_ = last_ = {key, value, 0};
      order_ = 0;
      return;
    }
    ++order_;
    last_ = {key, value, order_};
    if (value < min_.value)
      min_ = last_;
    else if (value > max_.value)
      max_ = last_;
  }
  /// Writes out the last column; call once, after the last add().
  void finish() { flush(); }

 private:
  /// A point of the current column and its place among the column's points (0: the first).
  struct Sample {
    double key{0.0};
    double value{0.0};
    std::int64_t order{0};
  };
  static constexpr int kNoColumn = -1;

  int columnOf(double key) const {
    const double column = std::floor((key - lower_) * columnsPerKey_);
    if (!(column > 0.0))
      return 0;
    return column >= lastColumn_ ? lastColumn_ : static_cast<int>(column);
  }
  void flush();

  DecimatedSeries& out_;
  double lower_{0.0};
  double columnsPerKey_{0.0};
  int lastColumn_{0};
  int column_{kNoColumn};
  std::int64_t order_{0};
  Sample first_{};
  Sample min_{};
  Sample max_{};
  Sample last_{};
};

/// The samples [begin, end) of a series with non-decreasing keys that a plot of [lower, upper]
/// draws: those inside and one neighbour on each side, so that the line runs on to the edges.
template <typename Key>
std::pair<int, int> samplesOver(int count, Key key, double lower, double upper) {
  // Binary searches over the sample index: the keys need not be stored in an array.
  int low = 0;
  int high = count;
  while (low < high) {
    const int middle = low + (high - low) / 2;
    if (key(middle) < lower)
      low = middle + 1;
    else
      high = middle;
  }
  const int begin = std::max(low - 1, 0);
  high = count;
  while (low < high) {
    const int middle = low + (high - low) / 2;
    if (key(middle) <= upper)
      low = middle + 1;
    else
      high = middle;
  }
  const int end = std::min(low + 1, count);
  return {begin, std::max(begin, end)};
}

/// Several series over the same keys (key(k), value_i(k)) for k = 0 ... count - 1, keys
/// non-decreasing, as drawn over `columns`, in one pass over the samples: `values(k, v)` writes
/// the value of series i at sample k to v[i], i < seriesCount, so that a run's history is read
/// once for all the curves it feeds. Each series is decimateSeries() of its own values.
template <typename Key, typename Values>
std::vector<DecimatedSeries> decimateSeriesSharingKeys(int count, int seriesCount, Key key,
                                                       Values values, const PixelColumns& columns) {
  std::vector<DecimatedSeries> out(std::max(seriesCount, 0));
  std::vector<double> sample(out.size());
  const auto [begin, end] = samplesOver(count, key, columns.lower, columns.upper);
  const long long limit = static_cast<long long>(kPointsPerPixelColumn) * columns.count;
  const bool everyPoint = end - begin <= limit;
  for (DecimatedSeries& series : out) {
    series.keys.reserve(everyPoint ? end - begin : limit);
    series.values.reserve(everyPoint ? end - begin : limit);
  }
  if (everyPoint) {
    for (int k = begin; k < end; ++k) {
      const double t = key(k);
      values(k, sample.data());
      for (int i = 0; i < seriesCount; ++i)
        if (std::isfinite(t) && std::isfinite(sample[i]))
          out[i].push(t, sample[i]);
    }
    return out;
  }
  std::vector<ColumnDecimator> decimators;
  decimators.reserve(out.size());
  for (DecimatedSeries& series : out)
    decimators.emplace_back(columns, series);
  for (int k = begin; k < end; ++k) {
    const double t = key(k);
    values(k, sample.data());
    for (int i = 0; i < seriesCount; ++i)
      decimators[i].add(t, sample[i]);
  }
  for (ColumnDecimator& decimator : decimators)
    decimator.finish();
  return out;
}

/// One series (key(k), value(k)), k = 0 ... count - 1, keys non-decreasing, as drawn over
/// `columns`: only the samples over [lower, upper] (samplesOver()), all of them when they are
/// at most kPointsPerPixelColumn per column, else at most kPointsPerPixelColumn per column with
/// every column's first, lowest, highest and last point. Non-finite points are left out.
template <typename Key, typename Value>
DecimatedSeries decimateSeries(int count, Key key, Value value, const PixelColumns& columns) {
  const auto one = [&value](int k, double* v) { v[0] = value(k); };
  return std::move(decimateSeriesSharingKeys(count, 1, key, one, columns).front());
}

/// The points pointAt(k) for k = begin ... end - 1 (pixels, a type with x() and y()), without
/// those within `minStep` pixels of the last point kept: a path of 10^6 steps costs what its
/// pixels cost. The last finite point is always kept, so the path ends where it should; points
/// with a non-finite coordinate are skipped. `keptSamples`, if given, receives the k of each
/// point kept.
template <typename Point, typename PointAt>
std::vector<Point> thinPolyline(int begin, int end, PointAt pointAt, double minStep,
                                std::vector<int>* keptSamples = nullptr) {
  std::vector<Point> kept;
  if (keptSamples)
    keptSamples->clear();
  const double minStepSquared = minStep * minStep;
  int dropped = -1;  // the last sample left out since the last one kept
  Point droppedPoint{};
  for (int k = begin; k < end; ++k) {
    const Point point = pointAt(k);
    if (!std::isfinite(point.x()) || !std::isfinite(point.y()))
      continue;
    if (!kept.empty()) {
      const double dx = point.x() - kept.back().x();
      const double dy = point.y() - kept.back().y();
      if (dx * dx + dy * dy < minStepSquared) {
        dropped = k;
        droppedPoint = point;
        continue;
      }
    }
    kept.push_back(point);
    if (keptSamples)
      keptSamples->push_back(k);
    dropped = -1;
  }
  if (dropped >= 0) {
    kept.push_back(droppedPoint);
    if (keptSamples)
      keptSamples->push_back(dropped);
  }
  return kept;
}

/// At most `limit` (>= 2) indices of 0 ... count - 1, evenly spaced, the first and the last
/// included; every index when count <= limit.
std::vector<int> evenlySpacedIndices(int count, int limit);

}  // namespace redlab
