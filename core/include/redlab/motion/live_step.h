#pragma once
/// \file
/// Resolved-rate tracking of a target that may move at any moment: the fixed-timestep loop of
/// the desktop app's live mode, kept Qt-free so that it is tested and benchmarked headlessly.
///
/// Each step plans x-dot = K (x^d - x) (a proportional version of Eq. 2.69 with no deadline),
/// limits its speed, resolves the joint rates with the problem's method (step 4 of Sec. 2.3)
/// and integrates q by Euler (Eq. 2.71). A target out of reach leaves the arm stretched toward
/// it: near the boundary J_e loses rank, the speed limit keeps x-dot small and the joint-rate
/// limit keeps an undamped method from throwing the arm around.

#include <string>

#include <Eigen/Core>

#include "redlab/methods/redundancy_problem.h"

namespace redlab {

/// Parameters of the live loop.
struct LiveStepOptions {
  double timeStep{1.0 / 60.0};  ///< dt (s): one display frame.
  double gain{4.0};             ///< K (1/s): the error closes with time constant 1/K.
  double maxSpeed{0.6};         ///< Largest |x-dot| of the position part (m/s).
  double maxAngularSpeed{2.0};  ///< Largest |phi-dot| for the pose task space (rad/s).
  /// Largest |q-dot_i| (rad/s or m/s). Larger rates scale the whole q-dot down, which keeps its
  /// direction; such a limited step is taken only if it reduces the tracking error.
  double maxJointRate{3.0};
};

/// What one live step did. The workspace fields are reused from step to step.
struct LiveStepResult {
  SolveStatus status{SolveStatus::Ok};
  std::string message{};              ///< Empty when the step was taken.
  Eigen::VectorXd x{};                ///< f(q) before the step.
  Eigen::VectorXd error{};            ///< x^d - x before the step (m, rad).
  Eigen::VectorXd plannedVelocity{};  ///< The commanded x-dot.
  Eigen::VectorXd jointRates{};       ///< q-dot actually applied (after the rate limit).
  /// Factor applied to the method's q-dot: 1 when within the joint-rate limit; less when the
  /// limit scaled it; 0 when no limited step reduced the error and the posture was held.
  double rateScale{1.0};
  RateStep rates{};         ///< Jacobian, task blocks and the method's resolution.
  Eigen::VectorXd trial{};  ///< Workspace of the limited-step search.
  Eigen::VectorXd trialX{};
  bool ok() const { return status == SolveStatus::Ok; }
};

/// Throws std::invalid_argument naming the field unless every option is finite and positive.
void checkLiveStepOptions(const LiveStepOptions& options);

/// Advances q by one live step toward `target` (m entries of the problem's task space) among
/// the obstacles of `environment` as they are at this instant. On a
/// method failure, or rates that are not finite, q is left untouched and result.status and
/// result.message say why, so the caller keeps the last good posture. Throws
/// std::invalid_argument for sizes that do not fit the problem. With `heldJoint` >= 0 (0-based)
/// that joint stays where it is and the others track the target without it
/// (resolveRatesHolding()): a user holds its link in a pose drag.
void liveStep(const RedundancyProblem& problem, const Environment& environment,
              VelocityResolver& resolver, const LiveStepOptions& options,
              const Eigen::VectorXd& target, Eigen::VectorXd& q, LiveStepResult& result,
              int heldJoint = -1);

}  // namespace redlab
