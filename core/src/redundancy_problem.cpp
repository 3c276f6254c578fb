#include "redlab/redundancy_problem.h"

#include "redundancy_problem_detail.h"

namespace redlab {

void resolveRates(const RedundancyProblem& problem, const Environment& environment,
                  VelocityResolver& resolver, const Eigen::VectorXd& q,
                  const Eigen::VectorXd& taskRate, RateStep& step) {
  endEffectorJacobian(problem.model, q, problem.space, step.jacobian);
  detail::resolveRatesWithJacobian(problem, environment, resolver, q, taskRate, step);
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
                              const Eigen::VectorXd& taskRate, RateStep& step) {
  step.blocks.resize(problem.tasks.size());
  for (std::size_t i = 0; i < problem.tasks.size(); ++i)
    problem.tasks[i]->evaluate(problem.model, q, environment, step.blocks[i]);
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
