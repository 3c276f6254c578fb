#include "redlab/redundancy_problem.h"

#include "redundancy_problem_detail.h"

namespace redlab {

void resolveRates(const RedundancyProblem& problem, VelocityResolver& resolver,
                  const Eigen::VectorXd& q, const Eigen::VectorXd& taskRate, RateStep& step) {
  endEffectorJacobian(problem.model, q, problem.space, step.jacobian);
  detail::resolveRatesWithJacobian(problem, resolver, q, taskRate, step);
}

namespace detail {

void resolveRatesWithJacobian(const RedundancyProblem& problem, VelocityResolver& resolver,
                              const Eigen::VectorXd& q, const Eigen::VectorXd& taskRate,
                              RateStep& step) {
  step.blocks.resize(problem.tasks.size());
  for (std::size_t i = 0; i < problem.tasks.size(); ++i)
    problem.tasks[i]->evaluate(problem.model, q, step.blocks[i]);
  stackTaskBlocks(step.blocks, problem.model.dof(), step.extra);
  if (problem.cost && resolver.settings().method == Method::NullSpace)
    gradientProjectionVector(*problem.cost, q, problem.costGain, step.secondary);
  else
    step.secondary.resize(0);
  resolver.resolve(step.jacobian, taskRate, step.extra, step.secondary, step.resolution);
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
