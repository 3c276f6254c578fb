#include "redlab/methods/redundancy_problem.h"
#include "redlab/methods/method_description.h"

#include <stdexcept>
#include <string>

#include "methods/redundancy_problem_detail.h"

namespace redlab {

void resolveRates(const RedundancyProblem& problem, const Environment& environment,
                  VelocityResolver& resolver, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& taskRate, RateStep& step) {
  endEffectorJacobian(problem.model, q, problem.space, step.jacobian);
  detail::resolveRatesWithJacobian(problem, environment, resolver, q, taskRate, step);
}

void resolveRatesHolding(const RedundancyProblem& problem, const Environment& environment,
                         VelocityResolver& resolver, const Eigen::VectorXd& q,
                         const Eigen::VectorXd& taskRate, int heldJoint, RateStep& step) {
  if (heldJoint < -1 || heldJoint >= problem.model.dof())
    throw std::invalid_argument("held joint " + std::to_string(heldJoint + 1) +
                                ": the arm has joints 1 to " + std::to_string(problem.model.dof()));
  endEffectorJacobian(problem.model, q, problem.space, step.jacobian);
  detail::resolveRatesWithJacobian(problem, environment, resolver, q, taskRate, step, heldJoint);
}

int taskRowCount(const RedundancyProblem& problem, const Environment& environment) {
  int rows = 0;
  for (const auto& task : problem.tasks)
    rows += task->rowCount(problem.model, environment);
  return rows;
}

namespace detail {

void resolveRatesWithJacobian(const RedundancyProblem& problem, const Environment& environment,
                              VelocityResolver& resolver, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& taskRate, RateStep& step, int heldJoint) {
  step.blocks.resize(problem.tasks.size());
  const Environment indexed(environment.obstacles(),
                            environment.broadPhase() ? environment.broadPhase() : &step.broadPhase);
  for (std::size_t i = 0; i < problem.tasks.size(); ++i)
    problem.tasks[i]->evaluate(problem.model, q, indexed, step.blocks[i]);
  stackTaskBlocks(step.blocks, problem.model.dof(), step.extra);
  if (problem.cost && methodInfo(resolver.settings().method).usesSecondaryVector)
    gradientProjectionVector(*problem.cost, q, problem.costGain, step.secondary);
  else
    step.secondary.resize(0);
  const bool holding = heldJoint >= 0;
  if (holding && !methodInfo(resolver.settings().method).needsRedundancyRows) {
    // A zero column takes the joint out of every row: each method then gives it no rate (the
    // minimum-norm and damped solutions, and configuration control's W_v term) and moves
    // the others as the arm without it would move.
    step.jacobian.col(heldJoint).setZero();
    if (step.extra.rows() > 0)
      step.extra.jacobian.col(heldJoint).setZero();
    if (step.secondary.size() > heldJoint)
      step.secondary[heldJoint] = 0.0;
  }
  resolver.resolve(step.jacobian, taskRate, step.extra, step.secondary, step.resolution);
  if (holding && step.resolution.jointRates.size() > heldJoint)
    step.resolution.jointRates[heldJoint] = 0.0;
}

}  // namespace detail

std::vector<std::string> activeTaskNames(const RateStep& step) {
  std::vector<std::string> names;
  for (const TaskBlock& block : step.blocks)
    if (block.activeRows() > 0)
      names.push_back(block.name);
  return names;
}

}  // namespace redlab
