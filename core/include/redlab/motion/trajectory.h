#pragma once
/// \file
/// Redundancy resolution at the position level by integrating joint rates along a planned
/// straight-line path (Sec. 2.3, steps 1-7, Eq. 2.67-2.72), or along a polyline or circle
/// (trajectory_path.h) tracked with x-dot_d + K_p (x_d - x).

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/methods/redundancy_problem.h"
#include "redlab/motion/trajectory_history.h"
#include "redlab/motion/trajectory_path.h"

namespace redlab {

/// How q_{k+1} is obtained from the joint rates (step 5).
enum class Integrator {
  Euler,        ///< q_{k+1} = q_k + q-dot_k dt (Eq. 2.71), the book's choice.
  RungeKutta4,  ///< Classical RK4 of q-dot(q) with the planned x-dot_k held over the interval.
};

/// The plan of steps 1-2: where to go, in how long, in how many intervals.
struct TrajectoryPlan {
  Eigen::VectorXd initialPosture{};  ///< q_1
  /// x^d (m entries of the problem's task space). A path other than a line does not use it
  /// (the scenario reader sets it to the path's end point, which the reports show).
  Eigen::VectorXd target{};
  double period{10.0};       ///< T (s)
  int intervals{1000};       ///< N
  double deceleration{2.0};  ///< alpha of Eq. 2.69 (> 0; the book uses 2 and 3)
  Integrator integrator{Integrator::Euler};
  /// The end-effector path; a line (the default) plans with Eq. 2.69 towards `target`, any
  /// other path plans x-dot_d(t_k) + pathGain (x_d(t_k) - x_k) and ignores `target` and alpha.
  TrajectoryPath path{};
  /// K_p (1/s) of a path other than a line: how fast a position error is pulled back.
  double pathGain{10.0};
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
  /// Line: distance of the position from the planned segment x_1 -> x^d; other paths:
  /// |x_k - x_d(t_k)|.
  double pathDeviation{0.0};
  std::vector<std::string> activeTasks{};
  Eigen::VectorXd singularValues{};  ///< Of J_e(q_k)
  SolveStatus status{SolveStatus::Ok};
  /// sns: the task scale s of the step (J_e q-dot = s x-dot); 1 for every other method and
  /// at the last instant, where nothing is resolved.
  double taskScale{1.0};
  std::vector<int> saturatedJoints{};  ///< sns: joints held at a bound (0-based, ascending)
};

/// The history of a run and its verdict.
struct TrajectoryResult {
  /// Every recorded instant, or only the last one when the run streamed its steps
  /// (TrajectoryRecording::keepEveryStep = false).
  TrajectoryHistory history{};
  /// Instants the run recorded, N + 1 for a complete run, whether kept or streamed.
  int recordedSteps{0};
  bool reachedTarget{false};
  double residual{0.0};  ///< |x_{N+1} - goal| over the position components (m)
  /// Where the run was to end: x^d for a line, x_d(T) for another path (its end point).
  Eigen::Vector2d goal{Eigen::Vector2d::Zero()};
  bool failed{false};  ///< The method failed at some step; the run stopped there.
  /// The run diverged (`failed` is set too): a posture went non-finite or some |q_i| passed
  /// kDivergedJointMagnitude; `message` reads "diverged at step k: " and the cause.
  bool diverged{false};
  bool cancelled{false};  ///< TrajectoryRecording::onStep asked the run to stop.
  std::string message{};

  /// Number of instants kept in the history (N + 1 for a complete run kept whole).
  int size() const { return history.steps(); }
  /// Column k (0-based) as a sample; throws std::out_of_range outside 0 ... size() - 1.
  TrajectorySample sample(int k) const;
  TrajectorySample last() const { return sample(size() - 1); }
  Eigen::VectorXd finalPosture() const { return history.q().col(size() - 1); }
  Eigen::VectorXd finalTaskPosition() const { return history.x().col(size() - 1); }
};

/// A run stops as diverged once any |q_i| passes this (m or rad), or at the first posture that
/// is not finite. No planar exercise comes near it, and a run stopped there leaves numbers that
/// every report prints in a short line, instead of integrating on towards infinity.
inline constexpr double kDivergedJointMagnitude = 1e6;

/// The memory a kept history may take by default (2 GiB): a run that would need more is
/// refused before it starts, with N, n and the obstacle count in the message.
constexpr std::size_t kHistoryBudgetBytes = std::size_t{2} << 30;

/// How a run hands out its steps.
struct TrajectoryRecording {
  /// Keep every instant in the result's history (the app plays the run back), or only the
  /// latest, so that memory does not grow with N (the CLI streams each step to its reports).
  bool keepEveryStep{true};
  /// Largest kept history in bytes (TrajectoryHistory::bytesFor()); 0 means no limit.
  std::size_t historyBudgetBytes{kHistoryBudgetBytes};
  /// Called after each recorded instant with the history, the column just written (always 0
  /// when streaming) and the instant's 0-based index (k - 1). Returning false cancels the
  /// run: it stops there with `cancelled` set, keeping what was recorded.
  std::function<bool(const TrajectoryHistory& history, int column, int index)> onStep{};
};

/// Throws std::invalid_argument naming the field when the plan does not fit the problem
/// (sizes, T <= 0, N <= 0, alpha outside (0, N] for a line, non-finite numbers; for another
/// path a pose task, findPathIssue() at the problem's x_1, K_p outside (0, kMaxPathGain]). Why
/// alpha <= N: along an ideally tracked line Eq. 2.69 multiplies the remaining error by 1 - alpha /
/// j at the step with j intervals left, so the first step (j = N) already overshoots when alpha >
/// N, and the product over j grows without bound (docs/methods.md, "The deceleration alpha").
void checkPlan(const RedundancyProblem& problem, const TrajectoryPlan& plan);

/// Readies `resolver` (set to the run's method) to solve column k of a kept run again as the
/// run solved it: the methods that read the posture (wln, sns) get step k after step k - 1,
/// so that wln compares |dH/dq| with the previous step's and the sns box holds the position
/// limits over the run's dt. Other methods are left as they are. Throws std::out_of_range
/// outside 0 ... steps - 1.
void beginRecordedStep(VelocityResolver& resolver, const ArmModel& model,
                       const TrajectoryHistory& history, int k);

/// True when a run of the problem records sns's task scale and saturated joints per step
/// (TrajectoryHistory::recordsSaturation()): only the sns method has them.
bool recordsSaturation(const RedundancyProblem& problem);

/// Throws std::invalid_argument when keeping every instant of the run would take more than
/// `budgetBytes` (0: no limit), naming N, n, the obstacle count and the memory.
void checkHistoryBudget(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                        const Environment& environment, std::size_t budgetBytes);

/// Runs steps 1-7 of Sec. 2.3 with the problem's method as step 4 among the obstacles of
/// `environment` (held still for the run) and records every step. A method failure (e.g. a
/// singular augmented Jacobian) stops the run, keeps the history up to the last good posture
/// and says so in `message`; so does a divergence (`diverged`, kDivergedJointMagnitude), whose
/// message names pathGainProblem() when the path's K_p dt is the cause. The front ends refuse
/// such a gain before a run (path_gain_stability.h); this function does not, so that a plan made
/// in code still ends with the reason.
TrajectoryResult runTrajectory(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                               const Environment& environment,
                               const TrajectoryRecording& recording = {});

}  // namespace redlab
