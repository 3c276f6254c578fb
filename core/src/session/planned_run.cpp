#include "redlab/session/planned_run.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace redlab {

void PlannedRun::install(TrajectoryResult run, RunReport report, const TrajectoryPlan& plan,
                         bool keepCursor) {
  run_ = std::move(run);
  summary_ = summarizeRun(report, plan);
  start_ = run_->history.x().col(0);
  outline_.clear();
  reference_.reset();
  cyclePostures_.clear();
  if (plan.path.type == PathType::Line) {
    target_ = plan.target;
  } else {
    target_ = run_->goal;
    const Eigen::Vector2d start = start_.head<2>();
    reference_.emplace(plan.path, start, plan.period);
    outline_ = pathOutline(plan.path, start);
  }
  // The faint arms of a circle's cycle ends, for a run that completed them all.
  if (plan.path.type == PathType::Circle && !report.failed && !report.cancelled)
    cyclePostures_ = report.cyclePostures;
  report_ = std::move(report);
  cursor_ = keepCursor ? clamped(cursor_) : 0;
  playbackTime_ = run_->history.time(cursor_);
}

bool PlannedRun::drop() {
  const bool had = run_.has_value();
  run_.reset();
  report_.reset();
  summary_ = RunSummary{};
  outline_.clear();
  reference_.reset();
  cyclePostures_.clear();
  cursor_ = 0;
  playbackTime_ = 0.0;
  return had;
}

std::optional<Eigen::Vector2d> PlannedRun::desiredPositionAtCursor() const {
  if (!reference_ || !run_)
    return std::nullopt;
  return reference_->position(run_->history.time(cursor_));
}

int PlannedRun::clamped(int sample) const {
  return run_ ? std::clamp(sample, 0, std::max(0, run_->size() - 1)) : 0;
}

void PlannedRun::setCursor(int sample) {
  moveCursor(sample);
  if (run_)
    playbackTime_ = run_->history.time(cursor_);
}

int PlannedRun::advance(double dt, double interval) {
  if (!run_)
    return 0;
  playbackTime_ += dt;
  const int last = run_->size() - 1;
  // Clamped before the conversion: a long jump (a frame of a day) does not overflow an int.
  const double reached = std::floor(playbackTime_ / interval + 1e-9);
  return static_cast<int>(std::clamp(reached, 0.0, static_cast<double>(last)));
}

}  // namespace redlab
