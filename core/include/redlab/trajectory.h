#pragma once
/// \file
/// Redundancy resolution at the position level by integrating joint rates along a planned
/// straight-line path (Sec. 2.3, steps 1-7, Eq. 2.67-2.72).

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/redundancy_problem.h"

namespace redlab {

/// How q_{k+1} is obtained from the joint rates (step 5).
enum class Integrator {
  Euler,        ///< q_{k+1} = q_k + q-dot_k dt (Eq. 2.71), the book's choice.
  RungeKutta4,  ///< Classical RK4 of q-dot(q) with the planned x-dot_k held over the interval.
};

/// The plan of steps 1-2: where to go, in how long, in how many intervals.
struct TrajectoryPlan {
  Eigen::VectorXd initialPosture{};  ///< q_1
  Eigen::VectorXd target{};          ///< x^d (m entries of the problem's task space)
  double period{10.0};               ///< T (s)
  int intervals{1000};               ///< N
  double deceleration{2.0};          ///< alpha of Eq. 2.69 (> 0; the book uses 2 and 3)
  Integrator integrator{Integrator::Euler};
  /// The run reports that it reached the target when |x_{N+1} - x^d| is at most this (m).
  double reachTolerance{1e-4};
};

/// One recorded instant k (k = 1 ... N + 1), assembled from the history on request.
struct TrajectorySample {
  double time{0.0};
  Eigen::VectorXd q{};
  Eigen::VectorXd jointRates{};        ///< q-dot_k from step 4; zero in the last sample
  Eigen::VectorXd x{};                 ///< x_k = f(q_k)
  Eigen::VectorXd plannedVelocity{};   ///< x-dot_k of Eq. 2.69
  Eigen::VectorXd achievedVelocity{};  ///< J_e(q_k) q-dot_k
  double pathDeviation{0.0};  ///< Distance of the position from the planned segment x_1 -> x^d
  std::vector<std::string> activeTasks{};
  Eigen::VectorXd taskWeights{};     ///< diag(W_c) over all stacked task rows
  Eigen::VectorXd singularValues{};  ///< Of J_e(q_k)
  SolveStatus status{SolveStatus::Ok};
};

/// The whole run, one column per recorded instant k = 1 ... N + 1 (column k - 1). Stored as
/// matrices so that recording a step costs no allocation.
struct TrajectoryHistory {
  Eigen::VectorXd time{};
  Eigen::MatrixXd q{};                 ///< n x steps
  Eigen::MatrixXd jointRates{};        ///< n x steps; the last column is zero
  Eigen::MatrixXd x{};                 ///< m x steps
  Eigen::MatrixXd plannedVelocity{};   ///< m x steps
  Eigen::MatrixXd achievedVelocity{};  ///< m x steps
  Eigen::VectorXd pathDeviation{};     ///< steps
  Eigen::MatrixXd taskWeights{};       ///< (stacked task rows) x steps
  Eigen::MatrixXd singularValues{};    ///< min(m, n) x steps
  /// Bit i set: problem.tasks[i] had an active row (at most 32 tasks are tracked).
  std::vector<std::uint32_t> activeTasks{};
  std::vector<SolveStatus> status{};
  std::vector<std::string> taskNames{};  ///< Names of problem.tasks, for the bits above

  int steps() const { return static_cast<int>(time.size()); }
  /// Names of the tasks active at column k.
  std::vector<std::string> activeTaskNames(int k) const;
};

/// The history of a run and its verdict.
struct TrajectoryResult {
  TrajectoryHistory history{};
  bool reachedTarget{false};
  double residual{0.0};  ///< |x_{N+1} - x^d| over the position components (m)
  bool failed{false};    ///< The method failed at some step; the run stopped there.
  std::string message{};

  /// Number of recorded instants (N + 1 for a complete run).
  int size() const { return history.steps(); }
  /// Column k (0-based) as a sample; throws std::out_of_range outside 0 ... size() - 1.
  TrajectorySample sample(int k) const;
  TrajectorySample last() const { return sample(size() - 1); }
  Eigen::VectorXd finalPosture() const { return history.q.col(size() - 1); }
};

/// Throws std::invalid_argument naming the field when the plan does not fit the problem
/// (sizes, T <= 0, N <= 0, alpha <= 0, non-finite numbers).
void checkPlan(const RedundancyProblem& problem, const TrajectoryPlan& plan);

/// Runs steps 1-7 of Sec. 2.3 with the problem's method as step 4 among the obstacles of
/// `environment` (held still for the run) and records every step. A method failure (e.g. a
/// singular augmented Jacobian) stops the run, keeps the history up to the last good posture
/// and says so in `message`.
TrajectoryResult runTrajectory(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                               const Environment& environment);

}  // namespace redlab
