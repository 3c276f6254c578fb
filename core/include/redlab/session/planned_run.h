#pragma once
/// \file
/// The lab session's planned run (Sec. 2.3) and its playback: the run on screen, its report and
/// summary (run_report.h, run_summary.h), the path it was planned along, and the cursor that
/// plays it back. A part of LabSession; it knows nothing of the scene it was planned for.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "redlab/motion/run_report.h"
#include "redlab/motion/run_summary.h"
#include "redlab/motion/trajectory.h"
#include "redlab/motion/trajectory_path.h"

namespace redlab {

/// The run on screen with its report, summary and playback cursor; empty until install().
class PlannedRun {
 public:
  /// Installs a kept run planned with `plan`, whose figures are `report`; the cursor stays
  /// where it was (clamped to the run) with `keepCursor`, else goes to 0.
  void install(TrajectoryResult run, RunReport report, const TrajectoryPlan& plan, bool keepCursor);
  /// Drops the run; returns whether there was one.
  bool drop();

  /// The run with every instant kept (empty without a run).
  const std::optional<TrajectoryResult>& trajectory() const { return run_; }
  /// The run's figures (empty without a run).
  const std::optional<RunReport>& report() const { return report_; }
  /// The run's summary, as the status line gives it right after planning.
  const RunSummary& summary() const { return summary_; }
  /// Where the run started, x_1 = f(q_1) (m entries), and the target it was planned to.
  const Eigen::VectorXd& start() const { return start_; }
  const Eigen::VectorXd& target() const { return target_; }
  /// The path other than a line as points to draw; empty for a line.
  const std::vector<Eigen::Vector2d>& outline() const { return outline_; }
  /// x_d(t) at the cursor's time; nullopt for a line or without a run.
  std::optional<Eigen::Vector2d> desiredPositionAtCursor() const;
  /// A completed circle run: q at the end of each cycle (k = c N / K + 1); else empty.
  const std::vector<Eigen::VectorXd>& cyclePostures() const { return cyclePostures_; }

  /// The sample on screen (0-based column of the history).
  int cursor() const { return cursor_; }
  /// The sample `sample` clamped to the run (0 without one).
  int clamped(int sample) const;
  /// Puts the cursor at `sample` (clamped), leaving the playback clock where it is.
  void moveCursor(int sample) { cursor_ = clamped(sample); }
  /// Puts the cursor at `sample` (clamped) and the playback clock at its time.
  void setCursor(int sample);
  /// Real-time playback: the clock dt further; returns the sample it has reached, on a run
  /// of `interval` seconds per step.
  int advance(double dt, double interval);

 private:
  std::optional<TrajectoryResult> run_{};
  std::optional<RunReport> report_{};
  RunSummary summary_{};
  Eigen::VectorXd start_{};
  Eigen::VectorXd target_{};
  std::vector<Eigen::Vector2d> outline_{};
  std::optional<PathReference> reference_{};  ///< Of the run's path, if not a line.
  std::vector<Eigen::VectorXd> cyclePostures_{};
  int cursor_{0};
  double playbackTime_{0.0};
};

}  // namespace redlab
