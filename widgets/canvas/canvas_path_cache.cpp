#include "canvas/canvas_path_cache.h"

#include "redlab/motion/series_decimation.h"

namespace redlab::gui {

const ThinnedPath& CanvasPathCache::path(const TrajectoryHistory& history,
                                         const ViewTransform& view) {
  const double* data = history.x().data();
  if (valid_ && data == data_ && history.steps() == steps_ && view.scale() == scale_ &&
      view.origin() == origin_)
    return path_;
  const TrajectoryHistory::ConstRows positions = history.x();
  const auto pixelAt = [&](int k) {
    return view.toPixels(Eigen::Vector2d(positions(0, k), positions(1, k)));
  };
  path_.points =
      thinPolyline<QPointF>(0, history.steps(), pixelAt, kPathStepPixels, &path_.samples);
  data_ = data;
  steps_ = history.steps();
  scale_ = view.scale();
  origin_ = view.origin();
  valid_ = true;
  return path_;
}

}  // namespace redlab::gui
