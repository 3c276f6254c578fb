#pragma once
/// \file
/// The end-effector path of the run on screen in pixels, thinned to what a reader can see and
/// kept from one paint to the next. Thinning reads every step of the history (at 10^6 steps that
/// is 144 MB, about 9 ms), while a frame of playback only moves the cursor; the canvas owns one
/// cache and drops it when its document plans another run.

#include <vector>

#include <QPointF>

#include "canvas/view_transform.h"
#include "redlab/motion/trajectory_history.h"

namespace redlab::gui {

/// The path in pixels; samples[i] is the step of points[i].
struct ThinnedPath {
  std::vector<QPointF> points{};
  std::vector<int> samples{};
};

class CanvasPathCache {
 public:
  /// A point of a path closer than this to the last one drawn adds nothing a reader can see.
  static constexpr double kPathStepPixels = 0.5;

  /// The run's path as `view` shows it: the kept one when nothing it depends on changed (the
  /// history's memory and length, the view's scale and origin), else thinned anew.
  const ThinnedPath& path(const TrajectoryHistory& history, const ViewTransform& view);
  /// Forgets the path: a new run may reuse the old one's memory, so the pointer check alone
  /// cannot tell them apart.
  void invalidate() { valid_ = false; }

 private:
  bool valid_{false};
  const double* data_{nullptr};
  int steps_{0};
  double scale_{0.0};
  QPointF origin_{};
  ThinnedPath path_{};
};

}  // namespace redlab::gui
