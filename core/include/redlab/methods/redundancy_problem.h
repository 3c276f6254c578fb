#pragma once
/// \file
/// Everything step 4 of the position-level algorithm needs to turn a planned end-effector
/// velocity into joint rates: the arm, the method, its additional tasks and a null-space cost.

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/broad_phase.h"
#include "redlab/environment/environment.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/costs.h"
#include "redlab/methods/tasks/additional_task.h"
#include "redlab/methods/velocity_resolver.h"

namespace redlab {

/// A redundancy-resolution problem: model plus method. It holds no per-step state: the
/// obstacles its tasks avoid arrive as an Environment with every evaluation.
struct RedundancyProblem {
  ArmModel model{};
  TaskSpace space{TaskSpace::Position};
  ResolverSettings settings{};
  /// Additional tasks, stacked in this order (augmented Jacobian, configuration control).
  std::vector<std::shared_ptr<const AdditionalTask>> tasks{};
  /// Cost Phi of the null-space method: v = -costGain * grad Phi (Eq. 2.21). Optional.
  std::shared_ptr<const CostFunction> cost{};
  double costGain{1.0};
};

/// Per-step workspace and answer of resolveRates(). Reusing one keeps steps allocation-light.
struct RateStep {
  Eigen::MatrixXd jacobian{};
  TaskBlock extra{};
  std::vector<TaskBlock> blocks{};
  Eigen::VectorXd secondary{};
  Resolution resolution{};
  /// The index of the obstacles the tasks ask when the caller's environment brings none, kept
  /// here so that it is built once per run rather than once per step.
  ObstacleBroadPhase broadPhase{};
};

/// Evaluates J_e(q), the additional tasks (among `environment`) and the cost gradient at q and
/// resolves J_e q-dot = x-dot with the problem's method. The answer is step.resolution.
void resolveRates(const RedundancyProblem& problem, const Environment& environment,
                  VelocityResolver& resolver, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& taskRate, RateStep& step);

/// resolveRates() with joint `heldJoint` (0-based) kept still, as while a user holds its link
/// in a pose drag: the method solves for the other joints, which go on tracking x-dot and the
/// tasks around it. The held joint's columns of J_e and J_c (and its entry of v) are zeroed
/// before the solve, and step.jacobian and step.extra keep them so: they are the arm's with
/// that joint locked. Its q-dot is exactly 0. The augmented method, whose square J_a would
/// turn singular, solves for every joint and the held joint's rate is then set to 0. A
/// `heldJoint` of -1 holds nothing; throws std::invalid_argument for one outside 0 ... n - 1.
void resolveRatesHolding(const RedundancyProblem& problem, const Environment& environment,
                         VelocityResolver& resolver, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& taskRate, int heldJoint, RateStep& step);

/// Number of stacked task rows the problem's tasks have among `environment`.
int taskRowCount(const RedundancyProblem& problem, const Environment& environment);

/// Names of the additional tasks with at least one active row in step.blocks.
std::vector<std::string> activeTaskNames(const RateStep& step);

}  // namespace redlab
