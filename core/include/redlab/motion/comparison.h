#pragma once
/// \file
/// Several methods (or one method with several parameter sets) on the same exercise, side by
/// side: the figures a lecture compares them by. Each variant is run by
/// runTrajectory() exactly as it would be alone, then checked with Box2D.

#include <optional>
#include <string>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"

namespace redlab {

/// One variant: a label and the problem (method, parameters, tasks, cost) it runs.
struct ComparisonVariant {
  std::string label{};
  RedundancyProblem problem{};
};

/// The figures of one variant over a run.
struct ComparisonFigures {
  std::string label{};
  double finalError{0.0};         ///< |x_{N+1} - x^d| over the position (m)
  double largestDeviation{0.0};   ///< Largest distance from the planned straight line (m)
  double largestJointRate{0.0};   ///< Largest |q-dot_i| over the run (rad/s or m/s)
  double smallestClearance{0.0};  ///< Box2D, links to obstacle bodies (m; +inf: none)
  int limitViolations{0};         ///< Samples with some joint outside [q_min, q_max]
  int collidingSteps{0};          ///< Samples with a link touching an obstacle's body (Box2D)
  /// A cyclic path (a circle, a closed polyline): jointDrift() after the last cycle the run
  /// completed, RunReport::cycleDrift.back(); empty for other paths and live rows.
  std::optional<double> cycleDrift{};
  double solveMillis{0.0};  ///< Wall time of runTrajectory (ms)
  bool reachedTarget{false};
  bool failed{false};
  std::string message{};
};

/// The row of one run's report (the solve time is left 0).
ComparisonFigures figuresOf(const std::string& label, const RunReport& report);

/// Figures of one kept run of the arm `model`: reportRun() of its history (the solve time is
/// left 0). A row needs only the arm, not the method or the plan.
ComparisonFigures figuresOf(const std::string& label, const ArmModel& model,
                            const TrajectoryResult& run, const std::vector<Obstacle>& obstacles,
                            const CollisionCheckOptions& options = {});

/// Runs every variant on the same plan and obstacles; one row per variant, in order, with the
/// runs themselves in `runs` when given. The default options check the links against the
/// obstacles' bodies, as the app and the CLI do. A variant runTrajectory() refuses (sizes that do
/// not fit) gets a failed row with the reason and an empty run; the others still run.
/// `recording` is handed to every run (its onStep sees the steps of each in turn); a run it
/// cancels ends the comparison there: the rows and runs stop with that cancelled one. The
/// variants' reports land in `reports` when given, one per row (a refused variant's says why).
std::vector<ComparisonFigures> compareVariants(const std::vector<ComparisonVariant>& variants,
                                               const TrajectoryPlan& plan,
                                               const std::vector<Obstacle>& obstacles,
                                               const CollisionCheckOptions& options = {},
                                               std::vector<TrajectoryResult>* runs = nullptr,
                                               const TrajectoryRecording& recording = {},
                                               std::vector<RunReport>* reports = nullptr);

/// Joints outside their limits at posture q (ignores buffers; one-sided limits count one side).
int jointsOutsideLimits(const ArmModel& model, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace redlab
