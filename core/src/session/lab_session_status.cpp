// LabSession, the status line's explanations: which joint is outside its range and what brings
// it back, what holds a stuck arm short of its target, and how to give the augmented method the
// task rows it needs.

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "redlab/methods/method_description.h"
#include "redlab/methods/task_description.h"
#include "redlab/methods/tasks/joint_limit_task.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/session/lab_defaults.h"
#include "redlab/session/lab_session.h"
#include "redlab/text/number_format.h"

namespace redlab {
namespace {

// Below this smallest singular value of J_e a stuck arm is said to be stretched or folded.
constexpr double kStuckSingularValue = 1e-2;

}  // namespace

std::string LabSession::waitsForPlan(long long intervals) {
  // Above the limit a keystroke does not start a run of minutes; the click it waits for is named.
  return "N = " + std::to_string(intervals) + ": press Plan (" + kPlanShortcut + ") to plan";
}

std::string LabSession::armStatus() const {
  return "Arm: " + std::to_string(model().dof()) + " joints";
}

void LabSession::setStatusNote(std::string note) {
  if (note == statusNote_)
    return;
  statusNote_ = std::move(note);
  changes_ |= kStatusChanged;
}

std::string LabSession::augmentedRowsHint() const {
  if (!methodInfo(settings().method).needsRedundancyRows)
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
    // The book's task asks for z-dot^d = 0 (Eq. 2.77); the app's k_q is its field to bring a
    // joint back, so the message names the field where it is set.
    const TaskParameter& recovery = taskParameter(TaskType::JointLimits, TaskField::RecoveryGain);
    const std::string kq = recovery.label;
    if (methodInfo(settings().method).usesSecondaryVector && scenario().cost)
      message += "the joint-range cost (Eq. 2.88) draws it back toward the middle";
    else if (task != tasks.end() && task->recoveryGain > 0.0 && resolvesTasks)
      message += "the joint-limit task brings it back (" + kq + " = " +
                 formatNumber(task->recoveryGain) + "/s)";
    else if (task != tasks.end() && resolvesTasks)
      message += "the joint-limit task only stops it going further (" + kq +
                 " = 0, as in the book's Eq. 2.77); to bring it back, set " + recovery.rowLabel +
                 " in the Solver panel";
    else
      message += "nothing brings it back (" + std::string(methodInfo(settings().method).key) +
                 " ignores joint-limit avoidance)";
    return message;
  }
  return {};
}

std::string LabSession::stuckMessage() const {
  const int n = model().dof();
  const Eigen::VectorXd& q = scene_.posture;
  const RateStep& rates = lastStep_.rates;
  // The links an obstacle holds first, then the joints at a limit, then the drag.
  std::vector<std::string> holds;
  std::vector<std::string> joints;
  std::vector<ObstacleHold> obstacleHolds;
  auto add = [](std::vector<std::string>& list, std::string hold) {
    if (std::find(list.begin(), list.end(), hold) == list.end())
      list.push_back(std::move(hold));
  };
  // The rows that hold the arm are the tasks' active ones, for a method that resolves them.
  const std::vector<std::shared_ptr<const AdditionalTask>>& tasks = scenario().problem.tasks;
  if (methodInfo(settings().method).usesTasks) {
    for (std::size_t t = 0; t < tasks.size() && t < rates.blocks.size(); ++t) {
      const TaskBlock& block = rates.blocks[t];
      if (dynamic_cast<const ObstacleAvoidanceTask*>(tasks[t].get())) {
        // One row per (obstacle, link) pair, obstacle-major (obstacle_task.h).
        for (int row = 0; row < block.rows(); ++row)
          if (block.weights[row] > 0.0)
            obstacleHolds.push_back({row % n, row / n});
      } else if (dynamic_cast<const JointLimitTask*>(tasks[t].get())) {
        for (int i = 0; i < block.rows() && i < n; ++i) {
          const std::optional<JointLimits>& limits = model().joints[i].limits;
          if (!limits || !(block.weights[i] > 0.0))
            continue;
          const bool upper = !std::isfinite(limits->lower) ||
                             (std::isfinite(limits->upper) && q[i] > limits->centre());
          const std::string unit = model().joints[i].type == JointType::Prismatic ? " m" : " rad";
          add(joints, "q" + std::to_string(i + 1) + " at its " + (upper ? "upper" : "lower") +
                          " limit (" + formatFixed(q[i], 3) + " of " +
                          formatNumber(upper ? limits->upper : limits->lower) + unit + ")");
        }
      }
    }
  }
  if (!obstacleHolds.empty())
    holds.push_back(describeObstacleHolds(std::move(obstacleHolds)));
  if (heldJoint_ >= 0)
    add(joints, "q" + std::to_string(heldJoint_ + 1) + " held by the pose drag");
  holds.insert(holds.end(), joints.begin(), joints.end());
  // A singular J_e has no direction left toward the target (an arm stretched toward one out
  // of reach, or folded).
  const Eigen::VectorXd& sigma = rates.resolution.singularValues;
  const double smallest = sigma.size() > 0 ? sigma.minCoeff() : 1.0;
  if (smallest < kStuckSingularValue)
    holds.push_back("the arm is stretched or folded (sigma_min = " + formatFixed(smallest, 4) +
                    "): the target is out of its reach from here");
  if (holds.empty())
    holds.push_back("nothing it avoids holds it; the method has come to rest here");
  std::string message = "The arm is stuck " +
                        formatFixed(1e3 * lastStep_.error.head<2>().norm(), 1) +
                        " mm short of the target: ";
  for (std::size_t i = 0; i < holds.size(); ++i)
    message += (i == 0 ? "" : "; ") + holds[i];
  return message + ". Move the target or pose the arm to free it";
}

}  // namespace redlab
