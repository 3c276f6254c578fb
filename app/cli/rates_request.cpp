#include "cli/rates_request.h"

#include <algorithm>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "cli/extra_task_option.h"
#include "cli/input_error.h"
#include "cli/list_parsing.h"
#include "cli/message_text.h"
#include "cli/parameter_flags.h"
#include "cli/scenario_argument.h"
#include "redlab/scenario/scenario.h"

namespace redlab::cli {
namespace {

// The arm of --arm and, for a scenario, its initial posture (the default --q).
struct ArmChoice {
  ArmModel arm;
  std::optional<Eigen::VectorXd> posture;
};

// A preset name wins over a scenario of the same name, so the book's arms stay one word.
ArmChoice armFromOption(const std::string& name) {
  if (name.empty())
    throw InputError("--arm", "got an empty value; give PRR, RRP or a scenario");
  if (std::optional<ArmModel> arm = presetArm(name))
    return {*arm, std::nullopt};
  std::string file;
  try {
    file = findScenario(name);
  } catch (const ScenarioError& error) {
    // A directory or a device is not an unknown arm: say what it is (and never open it).
    if (const std::optional<std::string> problem = fileKindProblem(name))
      throw InputError("--arm", quoteTyped(name) + " " + *problem);
    std::string known;
    for (const std::string& preset : presetArmNames())
      known += (known.empty() ? "" : " or ") + preset;
    throw InputError("--arm", "unknown arm " + quoteTyped(name) + " (choose " + known +
                                  " or a scenario): " + error.problem());
  }
  try {
    Scenario scenario = loadScenarioFile(file);
    if (scenario.problem.model.name.empty())
      scenario.problem.model.name = scenario.name;
    return {scenario.problem.model, scenario.plan.initialPosture};
  } catch (const ScenarioError& error) {
    throw InputError("--arm", compactScenarioMessage(error));
  }
}

TaskSpace taskSpaceFromOption(const std::string& name) {
  if (name == "position")
    return TaskSpace::Position;
  if (name == "pose")
    return TaskSpace::PositionOrientation;
  throw InputError("--task",
                   "unknown task space " + quoteTyped(name) + " (choose position or pose)");
}

Method methodFromOption(const std::string& key) {
  if (std::optional<Method> method = methodFromKey(key))
    return *method;
  std::string known;
  for (const MethodInfo& info : methodCatalogue())
    known += (known.empty() ? "" : ", ") + std::string(info.key);
  throw InputError("--method", "unknown method " + quoteTyped(key) + " (choose " + known + ")");
}

// "(only a, b and c do)": the keys of the methods `reads` accepts, in alphabetical order, as a
// reader scans a short list.
template <typename Reads>
std::string onlyMethodsReading(Reads reads) {
  std::vector<std::string> keys;
  for (const MethodInfo& info : methodCatalogue())
    if (reads(info))
      keys.push_back(info.key);
  std::sort(keys.begin(), keys.end());
  std::string text;
  for (std::size_t i = 0; i < keys.size(); ++i)
    text += (i == 0 ? "" : i + 1 == keys.size() ? " and " : ", ") + keys[i];
  return " (only " + text + (keys.size() == 1 ? " does)" : " do)");
}

// A parameter only some methods read is an error for the others: silently ignoring it would
// let a student believe it changed the answer. The same holds for the additional task: a
// method that does not resolve it (MethodInfo::usesTasks) would only report its error.
void rejectUnusedFlags(const RatesOptions& options, Method method) {
  const MethodInfo& info = methodInfo(method);
  for (const ParameterFlag& flag : parameterFlags()) {
    if (!options.parameter(flag.key) || info.parameter(flag.key))
      continue;
    throw InputError(std::string("--") + flag.key,
                     std::string("--method ") + info.key + " does not use " + flag.noun +
                         onlyMethodsReading([&](const MethodInfo& other) {
                           return other.parameter(flag.key) != nullptr;
                         }));
  }
  if (info.usesTasks || (!options.extra && !options.zdot))
    return;
  throw InputError(options.extra ? "--extra" : "--zdot",
                   std::string("--method ") + info.key + " does not use an additional task" +
                       onlyMethodsReading([](const MethodInfo& other) { return other.usesTasks; }));
}

const std::string& requiredOption(const std::optional<std::string>& value, const std::string& flag,
                                  const std::string& example) {
  if (!value)
    throw InputError(flag, "missing; it is required (e.g. " + flag + " " + example + ")");
  return *value;
}

std::string perJoint(const ArmModel& arm) {
  return "one per joint of the " + arm.name + " arm";
}

std::string perTaskCoordinate(TaskSpace space) {
  return space == TaskSpace::Position ? "one per task coordinate x1, x2"
                                      : "one per task coordinate x1, x2, phi";
}

Eigen::VectorXd jointList(const std::string& flag, const std::string& text, const ArmModel& arm) {
  const Eigen::VectorXd values = parseNumberList(flag, text);
  requireCount(flag, values, arm.dof(), perJoint(arm));
  return values;
}

Eigen::VectorXd taskList(const std::string& flag, const std::string& text, TaskSpace space) {
  const Eigen::VectorXd values = parseNumberList(flag, text);
  requireCount(flag, values, taskDimension(space), perTaskCoordinate(space));
  return values;
}

// The scalar parameters the method reads (--lambda into the field its lambda is kept in, Eq.
// 2.47 or 2.96; --gamma-max of sdls), each within the bound its description gives.
void applyScalarParameters(const RatesOptions& options, ResolverSettings& settings) {
  // rejectUnusedFlags() has made sure that the method reads every flag given.
  for (const MethodParameter& parameter : methodInfo(settings.method).parameters) {
    const std::optional<std::string> text = options.parameter(parameter.key);
    if (parameter.size != ParameterSize::Scalar || !text)
      continue;
    const std::string flag = std::string("--") + parameter.key;
    const double value = parseNumber(flag, *text);
    if (!withinBound(value, parameter.bound))
      throw InputError(flag, std::string("must be ") + boundText(parameter.bound) + ", got " +
                                 quoteTyped(*text));
    setScalarParameter(settings, parameter.field, value);
  }
}

// The augmented Jacobian J_a = [J_e; J_c] must be square (Eq. 2.36).
void requireSquareAugmentedJacobian(const RatesRequest& request, const RatesOptions& options) {
  const int redundancy = degreeOfRedundancy(request.arm, request.taskSpace);
  if (request.extra.rows() == redundancy)
    return;
  const std::string needed =
      std::string("--method ") + methodInfo(request.settings.method).key +
      " needs an additional task with exactly r = n - m = " + std::to_string(redundancy) +
      (redundancy == 1 ? " row" : " rows");
  if (!options.extra)
    throw InputError("--extra", needed + " (e.g. --extra orientation)");
  throw InputError("--extra", needed + "; the " + quoteTyped(*options.extra) + " task has " +
                                  std::to_string(request.extra.rows()) + " rows");
}

// A weight list of the method's description: the flag's values, checked against the
// parameter's bound, or the default of every entry.
Eigen::VectorXd weightList(const std::optional<std::string>& text, const MethodParameter& parameter,
                           const RatesRequest& request) {
  const std::string flag = std::string("--") + parameter.key;
  const bool perJoint = parameter.size == ParameterSize::PerJoint;
  if (!text)
    return Eigen::VectorXd::Constant(
        perJoint ? request.arm.dof() : taskDimension(request.taskSpace), parameter.defaultValue);
  const Eigen::VectorXd values =
      perJoint ? jointList(flag, *text, request.arm) : taskList(flag, *text, request.taskSpace);
  if (parameter.bound == ValueBound::Positive)
    requirePositive(flag, values);
  else if (parameter.bound == ValueBound::NonNegative)
    requireNonNegative(flag, values);
  return values;
}

// The weights are filled in, defaults included, so that the report shows the W matrices the
// method used.
void applyWeights(const RatesOptions& options, RatesRequest& request) {
  const MethodInfo& info = methodInfo(request.settings.method);
  if (const MethodParameter* we = info.parameter(ParameterField::MainWeights))
    request.settings.mainWeights = weightList(options.parameter(we->key), *we, request);
  if (const MethodParameter* wv = info.parameter(ParameterField::DampingWeights))
    request.settings.dampingWeights = weightList(options.parameter(wv->key), *wv, request);
  if (const MethodParameter* bounds = info.parameter(ParameterField::RateBounds))
    request.settings.rateBounds = weightList(options.parameter(bounds->key), *bounds, request);
}

// CLI11 hands an option the next argument even when that is another flag ("--lambda --json"),
// so that negative numbers get through; a value that is a flag means the value was forgotten.
void rejectFlagsAsValues(const RatesOptions& options) {
  std::vector<std::pair<std::string, std::optional<std::string>>> valued = {
      {"--q", options.q}, {"--xdot", options.xdot}};
  for (const ParameterFlag& flag : parameterFlags())
    valued.emplace_back(std::string("--") + flag.key, options.parameter(flag.key));
  valued.emplace_back("--extra", options.extra);
  valued.emplace_back("--zdot", options.zdot);
  for (const auto& [flag, value] : valued)
    if (value && value->rfind("--", 0) == 0)
      throw InputError(flag, "missing value (the next argument is the flag " +
                                 elideMiddle(singleLine(*value), 40) + ")");
}

}  // namespace

RatesRequest buildRatesRequest(const RatesOptions& options) {
  rejectFlagsAsValues(options);
  RatesRequest request;
  const ArmChoice choice = armFromOption(options.arm);
  request.arm = choice.arm;
  request.taskSpace = taskSpaceFromOption(options.task);
  request.settings.method = methodFromOption(options.method);
  rejectUnusedFlags(options, request.settings.method);
  const MethodInfo& info = methodInfo(request.settings.method);

  const std::string example = request.taskSpace == TaskSpace::Position ? "0.5,0" : "0.5,0,0";
  if (!options.q && choice.posture)
    request.q = *choice.posture;
  else
    request.q = jointList("--q", requiredOption(options.q, "--q", "0.25,pi/12,pi/3"), request.arm);
  request.taskRate =
      taskList("--xdot", requiredOption(options.xdot, "--xdot", example), request.taskSpace);
  applyScalarParameters(options, request.settings);
  request.extra = buildExtraTask(options, request.arm, request.q);
  if (info.needsRedundancyRows)
    requireSquareAugmentedJacobian(request, options);
  applyWeights(options, request);
  if (const MethodParameter* v = info.parameter(ParameterField::SecondaryVector))
    if (const std::optional<std::string> text = options.parameter(v->key))
      request.secondary = jointList(std::string("--") + v->key, *text, request.arm);

  // Singular values explain most failures, so every report shows them.
  request.settings.computeSingularValues = true;
  request.settings.keepMatrices = options.verbose;
  request.verbose = options.verbose;
  request.json = options.json;
  return request;
}

}  // namespace redlab::cli
