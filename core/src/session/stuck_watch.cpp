#include "redlab/session/stuck_watch.h"

#include <limits>

#include "session_detail.h"

namespace redlab {

bool StuckWatch::update(const LiveStepResult& step, double liveTime) {
  using session_detail::kStuckDistance;
  const bool watching = step.ok() && step.x.size() >= 2 && step.error.size() >= 2;
  // The step's x and error are those before it: a frame late, which a one-second watch
  // does not notice, and nothing to compute.
  if (!watching || step.error.head<2>().norm() < kStuckDistance || since_ < 0.0 ||
      (step.x.head<2>() - anchor_).norm() >= kStuckDistance) {
    if (watching)
      anchor_ = step.x.head<2>();
    since_ = watching ? liveTime : -1.0;
    stuck_ = false;
    return false;
  }
  if (!stuck_ && liveTime - since_ >= session_detail::kStuckSeconds) {
    stuck_ = true;
    reported_ = -std::numeric_limits<double>::infinity();
  }
  return stuck_;
}

bool StuckWatch::reportDue(double liveTime) {
  // The distance changes slowly: once a second is enough, not every frame.
  if (liveTime - reported_ < session_detail::kStuckSeconds)
    return false;
  reported_ = liveTime;
  return true;
}

void StuckWatch::restart() {
  since_ = -1.0;
  stuck_ = false;
}

}  // namespace redlab
