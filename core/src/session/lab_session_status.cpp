// LabSession, the status line's explanations: which joint is outside its range and what brings
// it back, and how to give the augmented method the task rows it needs.

#include <algorithm>
#include <string>

#include "redlab/number_format.h"
#include "redlab/session/lab_session.h"

namespace redlab {

std::string LabSession::augmentedRowsHint() const {
  if (settings().method != Method::Augmented)
    return {};
  const int wanted = model().dof() - taskDimension(scenario().problem.space);
  if (taskRowCount(scenario().problem, obstacles()) == wanted)
    return {};
  std::string hint = ". To fix it, keep exactly " + std::to_string(wanted) + " task row" +
                     (wanted == 1 ? "" : "s");
  // The orientation task is the one-row task a user can tick (n - m = 1 for a 3-joint arm).
  if (wanted == 1)
    hint += ": tick Hold orientation and untick the other tasks";
  return hint;
}

std::string LabSession::outsideRangeMessage() const {
  const Eigen::VectorXd& q = scene_.posture;
  for (int i = 0; i < model().dof(); ++i) {
    const std::optional<JointLimits>& limits = model().joints[i].limits;
    if (!limits || (q[i] >= limits->lower && q[i] <= limits->upper))
      continue;
    const bool below = q[i] < limits->lower;
    const std::string unit = model().joints[i].type == JointType::Prismatic ? " m" : " rad";
    std::string message = "q" + std::to_string(i + 1) + " is past its " +
                          (below ? "lower" : "upper") + " limit " +
                          formatNumber(below ? limits->lower : limits->upper) + unit + ": ";
    const std::vector<ScenarioTask>& tasks = scenario().tasks;
    const auto task = std::find_if(tasks.begin(), tasks.end(), [](const ScenarioTask& t) {
      return t.type == ScenarioTask::Type::JointLimits;
    });
    const bool resolvesTasks = methodInfo(settings().method).usesTasks;
    if (settings().method == Method::NullSpace && scenario().cost)
      message += "the joint-range cost (Eq. 2.88) draws it back toward the middle";
    else if (task != tasks.end() && task->recoveryGain > 0.0 && resolvesTasks)
      message +=
          "the joint-limit task brings it back (k_q = " + formatNumber(task->recoveryGain) + "/s)";
    else if (task != tasks.end() && resolvesTasks)
      message += "the joint-limit task only stops it going further (k_q = 0, as in the book)";
    else
      message += "nothing brings it back (" + std::string(methodInfo(settings().method).key) +
                 " ignores joint-limit avoidance)";
    return message;
  }
  return {};
}

}  // namespace redlab
