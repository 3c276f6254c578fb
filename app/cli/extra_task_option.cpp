#include "cli/extra_task_option.h"

#include <memory>

#include "cli/input_error.h"
#include "cli/list_parsing.h"
#include "cli/message_text.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/tasks/additional_task.h"

namespace redlab::cli {
namespace {

constexpr const char* kOrientation = "orientation";
constexpr const char* kJoints = "joints";

int extraTaskRows(const std::string& name, const ArmModel& arm) {
  return name == kOrientation ? 1 : arm.dof();
}

std::string perRow(const std::string& name, const ArmModel& arm) {
  return name == kOrientation ? "one for the orientation task"
                              : "one per joint of the " + arm.name + " arm";
}

// An absent list means `fallback` for every row.
Eigen::VectorXd rowValues(const std::optional<std::string>& text, const std::string& flag,
                          const std::string& name, const ArmModel& arm, double fallback) {
  const int rows = extraTaskRows(name, arm);
  if (!text)
    return Eigen::VectorXd::Constant(rows, fallback);
  const Eigen::VectorXd values = parseNumberList(flag, *text);
  requireCount(flag, values, rows, perRow(name, arm));
  return values;
}

}  // namespace

std::vector<std::string> extraTaskNames() {
  return {kOrientation, kJoints};
}

TaskBlock buildExtraTask(const RatesOptions& options, const ArmModel& arm,
                         const Eigen::VectorXd& q) {
  if (!options.extra) {
    const char* hint = "; add --extra orientation or --extra joints";
    if (options.zdot)
      throw InputError("--zdot", std::string("there is no additional task") + hint);
    if (options.parameter("wc"))
      throw InputError("--wc", std::string("there is no additional task") + hint);
    return TaskBlock{};
  }
  const std::string& name = *options.extra;
  if (name != kOrientation && name != kJoints)
    throw InputError("--extra", "unknown additional task " + quoteTyped(name) + " (choose " +
                                    kOrientation + " or " + kJoints + ")");
  const Eigen::VectorXd desiredRate = rowValues(options.zdot, "--zdot", name, arm, 0.0);
  // Without --wc every row gets the default of W_c that the method descriptions give.
  const double defaultWeight = catalogueParameter(ParameterField::TaskWeights)->defaultValue;
  const Eigen::VectorXd weights =
      rowValues(options.parameter("wc"), "--wc", name, arm, defaultWeight);
  requireNonNegative("--wc", weights);

  std::unique_ptr<AdditionalTask> task;
  if (name == kOrientation)
    task = std::make_unique<OrientationTask>(desiredRate[0], weights[0]);
  else
    task = std::make_unique<JointPositionTask>(desiredRate, weights);
  TaskBlock block;
  task->evaluate(arm, q, Environment{}, block);  // neither task reads the surroundings
  return block;
}

}  // namespace redlab::cli
