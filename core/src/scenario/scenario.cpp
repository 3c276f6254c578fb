// ScenarioError, building the problem from a scenario's plain data, and finding and reading
// scenario files. The JSON side lives in scenario_reader.cpp and scenario_writer.cpp.

#include "redlab/scenario/scenario.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>
#include <set>
#include <sstream>
#include <system_error>

#include "redlab/methods/costs.h"
#include "redlab/methods/tasks/additional_task.h"
#include "redlab/methods/tasks/joint_limit_task.h"
#include "scenario/executable_path.h"

// The build defines all three (core/CMakeLists.txt); these stand-ins only let the file compile
// alone. The first is relative to the directory of the installed executable.
#ifndef REDLAB_INSTALLED_SCENARIO_DIR
#define REDLAB_INSTALLED_SCENARIO_DIR "../share/redundancy-lab/scenarios"
#endif
#ifndef REDLAB_SCENARIO_DIR
#define REDLAB_SCENARIO_DIR "resources/scenarios"
#endif
#ifndef REDLAB_BUILD_DIR
#define REDLAB_BUILD_DIR ""
#endif

namespace redlab {

namespace fs = std::filesystem;

namespace {

// Larger files are not scenarios; refusing them early avoids reading a wrong path's gigabytes.
constexpr std::uintmax_t kMaxFileSize = 16u << 20;

std::string diagnostic(const std::string& source, const std::string& field,
                       const std::string& problem, int line, int column) {
  std::ostringstream out;
  out << (source.empty() ? "<scenario>" : source);
  if (line > 0) {
    out << ':' << line;
    if (column > 0)
      out << ':' << column;
  }
  out << ": ";
  if (!field.empty())
    out << field << ": ";
  out << problem;
  return out.str();
}

}  // namespace

double& taskNumber(ScenarioTask& task, TaskField field) {
  switch (field) {
    case TaskField::Rate:
      return task.rate;
    case TaskField::Weight:
      return task.weight;
    case TaskField::W0:
      return task.w0;
    case TaskField::RecoveryGain:
      return task.recoveryGain;
    default:
      throw std::invalid_argument("not a number of a scenario task");
  }
}

double taskNumber(const ScenarioTask& task, TaskField field) {
  return taskNumber(const_cast<ScenarioTask&>(task), field);
}

Eigen::VectorXd& taskList(ScenarioTask& task, TaskField field) {
  switch (field) {
    case TaskField::Rates:
      return task.rates;
    case TaskField::Weights:
      return task.weights;
    default:
      throw std::invalid_argument("not a list of a scenario task");
  }
}

const Eigen::VectorXd& taskList(const ScenarioTask& task, TaskField field) {
  return taskList(const_cast<ScenarioTask&>(task), field);
}

ScenarioTask defaultTask(TaskType type) {
  ScenarioTask task;
  task.type = type;
  for (const TaskParameter& parameter : taskDescription(type).parameters) {
    if (parameter.value == TaskValue::Number)
      taskNumber(task, parameter.field) = parameter.defaultValue;
    else if (parameter.field == TaskField::CriticalPoint)
      task.criticalPoint = static_cast<CriticalPointRule>(parameter.defaultChoice().value);
  }
  return task;  // the lists stay empty: their default in every row
}

namespace {

std::shared_ptr<const AdditionalTask> makeTask(const ScenarioTask& task) {
  switch (task.type) {
    case ScenarioTask::Type::Orientation:
      return std::make_shared<OrientationTask>(task.rate, task.weight);
    case ScenarioTask::Type::JointPositions:
      return std::make_shared<JointPositionTask>(task.rates, task.weights, task.joints);
    case ScenarioTask::Type::JointLimits:
      return std::make_shared<JointLimitTask>(task.w0, task.recoveryGain);
    case ScenarioTask::Type::Obstacles:
      return std::make_shared<ObstacleAvoidanceTask>(task.weight, task.criticalPoint,
                                                     task.recoveryGain);
  }
  throw std::invalid_argument("unknown scenario task type");
}

std::shared_ptr<const CostFunction> makeCost(const ScenarioCost& cost) {
  JointRangeWeights weights{cost.centre, cost.range, cost.gain};
  if (cost.type == ScenarioCost::Type::Quadratic)
    return std::make_shared<QuadraticJointRangeCost>(std::move(weights));
  return std::make_shared<PNormJointRangeCost>(std::move(weights), cost.p);
}

bool isRegularFile(const fs::path& path) {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

}  // namespace

ScenarioError::ScenarioError(std::string source, std::string field, std::string problem, int line,
                             int column)
    : std::runtime_error(diagnostic(source, field, problem, line, column)),
      source_(std::move(source)),
      field_(std::move(field)),
      problem_(std::move(problem)),
      line_(line),
      column_(column) {}

void rebuildScenarioProblem(Scenario& scenario) {
  RedundancyProblem& problem = scenario.problem;
  checkObstacles(scenario.obstacles);
  problem.tasks.clear();
  for (const ScenarioTask& task : scenario.tasks)
    problem.tasks.push_back(makeTask(task));
  problem.cost = scenario.cost ? makeCost(*scenario.cost) : nullptr;
  problem.costGain = scenario.cost ? scenario.cost->stepGain : 1.0;
}

bool sameScenario(const Scenario& a, const Scenario& b) {
  return toJson(a) == toJson(b);
}

TrajectoryResult runTrajectory(const Scenario& scenario) {
  return runTrajectory(scenario.problem, scenario.plan, scenario.obstacles);
}

RedundancyProblem variantProblem(const Scenario& scenario, const ScenarioVariant& variant) {
  RedundancyProblem problem = scenario.problem;
  problem.settings = variant.settings;
  if (variant.tasks) {
    problem.tasks.clear();
    for (const ScenarioTask& task : *variant.tasks)
      problem.tasks.push_back(makeTask(task));
  }
  if (variant.replacesCost) {
    problem.cost = variant.cost ? makeCost(*variant.cost) : nullptr;
    problem.costGain = variant.cost ? variant.cost->stepGain : 1.0;
  }
  return problem;
}

InitialRates resolveInitialRates(const Scenario& scenario, const ResolverSettings& settings) {
  RedundancyProblem problem = scenario.problem;
  problem.settings = settings;
  const Eigen::VectorXd& q = scenario.plan.initialPosture;
  InitialRates rates;
  rates.taskRate = scenario.velocity ? scenario.velocity->taskRate
                                     : Eigen::VectorXd::Zero(taskDimension(problem.space));
  VelocityResolver resolver(settings);
  resolver.beginStep(problem.model, q, 0.0);  // no step length: a single solve, as `rates`
  resolveRates(problem, Environment(scenario.obstacles), resolver, q, rates.taskRate, rates.step);
  if (scenario.velocity && scenario.velocity->secondary.size() > 0) {
    // The file's v replaces the cost's step; J_e and the tasks stay as evaluated.
    rates.step.secondary = scenario.velocity->secondary;
    resolver.resolve(rates.step.jacobian, rates.taskRate, rates.step.extra, rates.step.secondary,
                     rates.step.resolution);
  }
  return rates;
}

LiveStepOptions liveStepOptions(const ScenarioLive& live, LiveStepOptions base) {
  base.gain = live.gain;
  base.maxSpeed = live.maxSpeed;
  return base;
}

std::optional<std::string> fileKindProblem(const std::string& path) {
  if (path.empty())
    return std::nullopt;
  std::error_code error;
  // status() follows symbolic links, so a link to /dev/zero is reported as the device it is,
  // and a loop of links is an error of its own (ELOOP), not a missing file.
  const fs::file_status status = fs::status(path, error);
  if (error == std::errc::too_many_symbolic_link_levels)
    return "is a loop of symbolic links (too many levels of symbolic links)";
  if (error || !fs::exists(status) || fs::is_regular_file(status))
    return std::nullopt;
  switch (status.type()) {
    case fs::file_type::directory:
      return "is a directory, not a scenario file";
    case fs::file_type::character:
      return "is not a regular file (a character device); give a scenario .json file";
    case fs::file_type::block:
      return "is not a regular file (a block device); give a scenario .json file";
    case fs::file_type::fifo:
      return "is not a regular file (a FIFO); give a scenario .json file";
    case fs::file_type::socket:
      return "is not a regular file (a socket); give a scenario .json file";
    default:
      return "is not a regular file; give a scenario .json file";
  }
}

Scenario loadScenarioFile(const std::string& path) {
  // Asked before anything opens the path: opening a FIFO blocks until a writer comes, and
  // file_size() of one only says "Operation not supported".
  if (const std::optional<std::string> problem = fileKindProblem(path))
    throw ScenarioError(path, "", *problem);
  std::error_code error;
  const std::uintmax_t size = fs::file_size(path, error);
  if (error)
    throw ScenarioError(path, "", "cannot read the file: " + error.message());
  if (size > kMaxFileSize)
    throw ScenarioError(
        path, "", "the file is " + std::to_string(size >> 20) + " MB, too large for a scenario");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ScenarioError(path, "", std::string("cannot open the file: ") + std::strerror(errno));
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  if (in.bad())
    throw ScenarioError(path, "", "reading the file failed");

  Scenario scenario = parseScenario(text, path);
  const std::string stem = fs::path(path).stem().string();
  if (stem != scenario.name)
    scenario.warnings.push_back("name: \"" + scenario.name + "\" differs from the file name \"" +
                                fs::path(path).filename().string() +
                                "\"; scenarios are looked up by file name");
  return scenario;
}

std::vector<std::string> scenarioSearchPaths() {
  std::vector<std::string> paths;
  // An installed copy reads the scenarios installed with it, found from its own location so
  // that a moved prefix keeps working; a build tree has no such directory.
  const fs::path executable = detail::executablePath();
  if (!executable.empty()) {
    const fs::path installed =
        (executable.parent_path() / REDLAB_INSTALLED_SCENARIO_DIR).lexically_normal();
    std::error_code error;
    if (fs::is_directory(installed, error))
      paths.push_back(installed.string());
  }
  if (const char* variable = std::getenv("REDLAB_SCENARIOS")) {
    std::stringstream list(variable);
    std::string directory;
    while (std::getline(list, directory, ':'))
      if (!directory.empty())
        paths.push_back(directory);
    return paths;
  }
  // The checkout's files only for programs inside the build tree (the tests, a developer's
  // run); an installed copy must not depend on a source tree that may be gone or changed.
  // Where the system does not name the executable, the checkout is the only guess left.
  if (executable.empty() || detail::isWithin(executable, REDLAB_BUILD_DIR))
    paths.push_back(REDLAB_SCENARIO_DIR);
  return paths;
}

std::vector<std::string> listScenarioFiles() {
  std::vector<std::string> files;
  std::set<std::string> seen;
  for (const std::string& directory : scenarioSearchPaths()) {
    std::error_code error;
    std::vector<fs::path> found;
    for (fs::directory_iterator it(directory, error), end; !error && it != end; it.increment(error))
      if (it->path().extension() == ".json" && isRegularFile(it->path()))
        found.push_back(it->path());
    std::sort(found.begin(), found.end());
    for (const fs::path& file : found)
      if (seen.insert(file.filename().string()).second)
        files.push_back(file.string());
  }
  return files;
}

std::string findScenario(const std::string& nameOrPath) {
  if (isRegularFile(nameOrPath))
    return nameOrPath;
  const std::vector<std::string> directories = scenarioSearchPaths();
  const bool bareName = nameOrPath.find('/') == std::string::npos && !nameOrPath.empty();
  if (bareName) {
    const std::string file =
        fs::path(nameOrPath).extension() == ".json" ? nameOrPath : nameOrPath + ".json";
    for (const std::string& directory : directories) {
      const fs::path candidate = fs::path(directory) / file;
      if (isRegularFile(candidate))
        return candidate.string();
    }
  }
  std::string looked;
  for (const std::string& directory : directories)
    looked += (looked.empty() ? "" : ", ") + directory;
  if (looked.empty())
    looked = "no directory";
  throw ScenarioError(nameOrPath, "",
                      bareName ? "no such scenario; looked in " + looked +
                                     " (set REDLAB_SCENARIOS to search other directories)"
                               : "no such file");
}

}  // namespace redlab
