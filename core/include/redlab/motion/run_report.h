#pragma once
/// \file
/// The figures of one run of Sec. 2.3, summed one recorded instant at a time while the run
/// streams (TrajectoryRecording::onStep), so that a streamed run (the CLI, which keeps no
/// history) and a kept one (the app) report the same numbers from the same code. Every front
/// end reads them from here: `run` and `run --json`, the app's run summary, the compare table.
///
/// What a RunReport holds, with units (joint quantities are in each joint's own unit: rad for
/// a revolute joint, m for a prismatic one):
///  - the largest path error max_k |x_k - x_d(t_k)| (m; along a line, the largest distance
///    from the planned segment x_1 -> x^d) and the end error |x_{N+1} - goal| (m);
///  - the drift of a cyclic path: q at the end of each cycle and |q - q_1| there (the norm
///    over all joints together, metres and radians alike, jointDrift());
///  - Box2D's verdict against the obstacles' bodies (contacts, touches, smallest clearance in m)
///    and the steps with a link line inside a surface of influence r_o;
///  - the steps with some joint outside [q_min, q_max] and the largest |q-dot_i| (rad/s or m/s);
///  - sns's task scale s and its slowed steps, and each additional task's active steps.

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/collision_check.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/motion/trajectory.h"

namespace redlab {

/// A polyline whose last point is this close to its start x_1 (m) is closed: it is one cycle,
/// and its run reports the drift |q(T) - q_1| as a circle of one cycle does.
inline constexpr double kClosedPathGap = 1e-6;

/// |q - q_1|: the Euclidean norm over all joints, each in its own unit (rad or m), so that an
/// arm with prismatic joints adds metres and radians in one number. How far the joints failed to
/// return after a cyclic path (Klein and Huang's repeatability); 0 when they came back exactly.
double jointDrift(const Eigen::Ref<const Eigen::VectorXd>& q,
                  const Eigen::Ref<const Eigen::VectorXd>& q1);

/// True for a polyline whose last point lies within kClosedPathGap of its start x_1.
bool isClosedPath(const TrajectoryPath& path, const Eigen::Vector2d& start);

/// The figures of one run (see the file comment for what they mean and their units).
struct RunReport {
  int recordedSteps{0};  ///< Instants the run recorded, N + 1 for a complete run.
  bool reachedTarget{false};
  bool failed{false};  ///< The method failed at some step; the run stopped there.
  bool cancelled{false};
  std::string message{};  ///< The run's own message (why it failed), or empty.

  double maxPathError{0.0};  ///< max_k TrajectoryHistory::pathDeviation (m)
  double endError{0.0};      ///< |x_{N+1} - goal| over the position components (m)

  /// Cycles of the path: K of a circle, 1 of a closed polyline (isClosedPath()), else 0.
  int cycles{0};
  /// A closed polyline (cycles counts it as one).
  bool closedPath{false};
  /// q at the end of each cycle the run completed (step k = c N / K + 1) ...
  std::vector<Eigen::VectorXd> cyclePostures{};
  /// ... and jointDrift() of it from q_1.
  std::vector<double> cycleDrift{};

  /// Box2D against the obstacles' bodies, at every recorded instant (nothing without obstacles).
  RunCollisionSummary contacts{};
  /// Instants with a link's line inside some surface of influence r_o (where avoidance acts).
  int soiSteps{0};
  /// Instants with some joint outside its limits (jointsOutsideLimits() > 0).
  int limitViolationSteps{0};
  /// Largest |q-dot_i| over the run (rad/s or m/s).
  double maxJointRate{0.0};
  /// sns only (recordsSaturation()): the task scale and saturated joints over the steps.
  std::optional<SaturationTally> saturation{};
  /// Every additional task of the problem with the instants in which it had an active row.
  std::vector<std::pair<std::string, int>> activeTaskSteps{};
};

/// Fills a RunReport from a run's instants as they come: hand add() to
/// TrajectoryRecording::onStep (or call it for each column of a kept history), then finish().
/// Needs nothing but the instant just recorded, so memory does not grow with N.
class RunReporter {
 public:
  /// Keeps references to `problem`, `plan` and `obstacles`, which must outlive the reporter.
  /// `bodies` is how the Box2D check builds the links and obstacles (the default: against the
  /// bodies, as the app and the CLI check).
  RunReporter(const RedundancyProblem& problem, const TrajectoryPlan& plan,
              const std::vector<Obstacle>& obstacles, const CollisionCheckOptions& bodies = {});
  RunReporter(const RunReporter&) = delete;
  RunReporter& operator=(const RunReporter&) = delete;

  /// Adds instant `index` (0-based, k - 1, in increasing order), stored in `column` of the history.
  void add(const TrajectoryHistory& history, int column, int index);
  /// The report, with the run's verdict (end error, reached, failed) taken from `result`.
  RunReport finish(const TrajectoryResult& result);
  /// The figures so far.
  const RunReport& report() const { return report_; }

 private:
  const RedundancyProblem& problem_;
  const TrajectoryPlan& plan_;
  const std::vector<Obstacle>& obstacles_;
  RunCollisionMonitor bodies_;
  RunCollisionMonitor insideSoi_;
  std::vector<int> activeSteps_;
  Eigen::VectorXd q1_;
  int cycleSteps_{0};  ///< Intervals per cycle, 0 while the path has no cycles.
  RunReport report_;
};

/// The report of a kept run: every column of its history through a RunReporter.
RunReport reportRun(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                    const std::vector<Obstacle>& obstacles, const TrajectoryResult& run,
                    const CollisionCheckOptions& bodies = {});

/// Every instant kept in a run's history through a RunCollisionMonitor.
RunCollisionSummary checkTrajectory(const ArmModel& model, const TrajectoryResult& run,
                                    const std::vector<Obstacle>& obstacles,
                                    const CollisionCheckOptions& options = {});

/// Instants of a run in which some link's line (its axis, the segment Eq. 2.102 measures) is
/// inside or on some obstacle's surface of influence r_o: checkTrajectory() with
/// linkLineVersusSoi(). Being there is no collision; it is where the avoidance task acts.
int stepsInsideSurfaceOfInfluence(const ArmModel& model, const TrajectoryResult& run,
                                  const std::vector<Obstacle>& obstacles);

}  // namespace redlab
