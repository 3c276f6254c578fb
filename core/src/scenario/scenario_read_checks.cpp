// The checks of a scenario file that need several of its sections.

#include <algorithm>
#include <string>

#include "redlab/environment/environment.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/methods/task_description.h"
#include "scenario/scenario_reader_detail.h"

namespace redlab::scenario_detail {

std::string augmentedRowsProblem(const Scenario& scenario, const ResolverSettings& settings, int n,
                                 int m) {
  if (!methodInfo(settings.method).needsRedundancyRows)
    return {};
  // The rows the tasks stack among the file's obstacles, counted by the tasks themselves.
  const int rows = taskRowCount(scenario.problem, Environment(scenario.obstacles));
  if (n - m >= 0 && rows == n - m)
    return {};
  return "the augmented method needs exactly n - m = " + std::to_string(n - m) +
         " task rows (Eq. 2.36), these tasks have " + std::to_string(rows);
}

void checkTasksAgainstMethod(const Field& root, const Scenario& scenario, int n, int m,
                             WarningList& warnings) {
  const MethodInfo& info = methodInfo(scenario.problem.settings.method);
  const std::string methodKey = info.key;
  const std::string tasksPath = root.memberPath("tasks");
  if (!scenario.tasks.empty() && !info.usesTasks)
    warnings.add(tasksPath, "method \"" + methodKey +
                                "\" does not use additional tasks; they are only evaluated "
                                "(their error is reported)");
  if (!info.needsRedundancyRows)
    return;
  const bool partTime =
      std::any_of(scenario.tasks.begin(), scenario.tasks.end(),
                  [](const ScenarioTask& task) { return taskDescription(task.type).partTime; });
  if (const std::string problem = augmentedRowsProblem(scenario, scenario.problem.settings, n, m);
      !problem.empty())
    throw ScenarioError(scenario.source, tasksPath, problem);
  if (partTime)
    warnings.add(tasksPath,
                 "part-time tasks (joint_limits, obstacles) have zero rows while "
                 "inactive, which makes the augmented Jacobian singular");
}

void crossCheck(const Field& root, const Scenario& scenario, int n, int m, WarningList& warnings) {
  const ArmModel& arm = scenario.problem.model;
  if (n <= m)
    warnings.add(root.memberPath("arm"), "the arm has " + std::to_string(n) +
                                             " joints for a task of dimension " +
                                             std::to_string(m) + ", so it is not redundant");
  for (int i = 0; i < n; ++i) {
    const auto& limits = arm.joints[static_cast<std::size_t>(i)].limits;
    const double q = scenario.plan.initialPosture[i];
    if (limits && (q < limits->lower || q > limits->upper))
      warnings.add(root.memberPath("initial_posture") + "[" + std::to_string(i) + "]",
                   "joint " + std::to_string(i + 1) + " starts outside its limits");
  }
  bool hasObstacleTask = false;
  for (std::size_t i = 0; i < scenario.tasks.size(); ++i) {
    const ScenarioTask& task = scenario.tasks[i];
    const std::string path = root.memberPath("tasks") + "[" + std::to_string(i) + "]";
    if (task.type == ScenarioTask::Type::Obstacles) {
      hasObstacleTask = true;
      if (scenario.obstacles.empty())
        throw ScenarioError(scenario.source, path,
                            "the obstacles task needs at least one entry in \"obstacles\"");
    }
    if (task.type == ScenarioTask::Type::JointLimits &&
        std::none_of(arm.joints.begin(), arm.joints.end(),
                     [](const Joint& joint) { return joint.limits.has_value(); }))
      warnings.add(path, "no joint has limits, so this task never becomes active");
  }
  if (!scenario.obstacles.empty() && !hasObstacleTask)
    warnings.add(root.memberPath("obstacles"),
                 "there is no \"obstacles\" task, so the arm does not avoid them");
  if (scenario.cost && !methodInfo(scenario.problem.settings.method).usesSecondaryVector)
    warnings.add(root.memberPath("cost"), "only the \"nullspace\" method uses a cost");
}

}  // namespace redlab::scenario_detail
