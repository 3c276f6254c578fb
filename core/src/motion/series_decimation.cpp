#include "redlab/motion/series_decimation.h"

namespace redlab {

ColumnDecimator::ColumnDecimator(const PixelColumns& columns, DecimatedSeries& out)
    : out_(out), lower_(columns.lower), lastColumn_(std::max(columns.count, 1) - 1) {
  const double span = columns.upper - columns.lower;
  // An empty or reversed interval puts every point in one column rather than dividing by zero.
  columnsPerKey_ = span > 0.0 && std::isfinite(span) ? std::max(columns.count, 1) / span : 0.0;
}

void ColumnDecimator::flush() {
  if (column_ == kNoColumn)
    return;
  out_.push(first_.key, first_.value);
  // The lowest and the highest in the order they came, so that the line between them is the
  // column's vertical extent; either may be the first or the last point, already written.
  // (Both are the first point when every value of the column is equal.)
  const Sample* extremes[2] = {&min_, &max_};
  if (max_.order < min_.order)
    std::swap(extremes[0], extremes[1]);
  for (const Sample* extreme : extremes) {
    if (extreme->order != first_.order && extreme->order != last_.order)
      out_.push(extreme->key, extreme->value);
  }
  if (last_.order != first_.order)
    out_.push(last_.key, last_.value);
  column_ = kNoColumn;
}

std::vector<int> evenlySpacedIndices(int count, int limit) {
  std::vector<int> indices;
  if (count <= 0)
    return indices;
  limit = std::max(limit, 2);
  if (count <= limit) {
    indices.resize(count);
    for (int k = 0; k < count; ++k)
      indices[k] = k;
    return indices;
  }
  indices.reserve(limit);
  const double step = static_cast<double>(count - 1) / (limit - 1);
  for (int i = 0; i < limit; ++i)
    indices.push_back(static_cast<int>(std::lround(i * step)));
  indices.back() = count - 1;
  return indices;
}

}  // namespace redlab
