// parseScenario(): JSON text -> validated Scenario. Every check names the field it is about;
// docs/scenario-format.md lists the same rules for people writing files. Each section has a
// file of its own (scenario_reader_detail.h); this one reads the top level and the compare
// variants, and puts the sections together.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "redlab/methods/method_description.h"
#include "scenario/scenario_reader_detail.h"

namespace redlab {

namespace {

using scenario_detail::checkPathStart;
using scenario_detail::checkReachable;
using scenario_detail::checkTasksAgainstMethod;
using scenario_detail::crossCheck;
using scenario_detail::Field;
using scenario_detail::kMaxObstacles;
using scenario_detail::kMaxTasks;
using scenario_detail::optionalString;
using scenario_detail::readArm;
using scenario_detail::readChoice;
using scenario_detail::readCost;
using scenario_detail::readMethod;
using scenario_detail::readObstacle;
using scenario_detail::readPath;
using scenario_detail::readTask;
using scenario_detail::readTrajectory;
using scenario_detail::WarningList;

// Compare mode draws at most four ghost arms, each in its own colour and dash, beside the
// scene's own; a fifth would look like the first.
constexpr std::size_t kMaxVariants = 4;

int readVersion(const Field& field) {
  const double version = field.number();
  if (version != std::floor(version) || version < 1.0)
    field.fail("must be a whole number from 1 to " + std::to_string(kScenarioFormatVersion) +
               ", got " + formatNumber(version));
  if (version > kScenarioFormatVersion)
    field.fail("version " + formatNumber(version) + " is newer than this program reads (" +
               std::to_string(kScenarioFormatVersion) + "); update Redundancy Lab");
  return static_cast<int>(version);
}

// The name doubles as the file's stem (findScenario looks it up), so it must be a safe file
// name on every system (scenario_names.h has the rule, which saving a copy follows too).
std::string readName(const Field& field) {
  const std::string name = field.string();
  if (const std::string problem = scenario_detail::nameProblem(name); !problem.empty())
    field.fail(problem);
  return name;
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& sourceName) {
  const scenario_detail::Json document = scenario_detail::parseDocument(text, sourceName);
  const Field root(document, "", sourceName);
  if (!document.is_object())
    root.fail("a scenario is a JSON object, got " + scenario_detail::describeType(document));
  root.allowOnly({"version", "name", "title", "description", "arm", "task_space", "initial_posture",
                  "target", "path", "trajectory", "velocity", "method", "tasks", "cost",
                  "obstacles", "compare", "lesson", "live"});
  const int version = readVersion(root.member("version"));

  Scenario scenario;
  scenario.source = sourceName;
  WarningList warnings(scenario.warnings);
  scenario.name = readName(root.member("name"));
  scenario.title = optionalString(root, "title", scenario.name);
  scenario.description = optionalString(root, "description", "");

  RedundancyProblem& problem = scenario.problem;
  if (const auto space = root.optionalMember("task_space"))
    problem.space = readChoice(*space, scenario_detail::taskSpaceNames(), "task space");
  problem.model = readArm(root.member("arm"), warnings);
  const int n = problem.model.dof();
  const int m = taskDimension(problem.space);

  TrajectoryPlan& plan = scenario.plan;
  plan.initialPosture = root.member("initial_posture").vector(n, "one per joint");
  if (const auto path = root.optionalMember("path"))
    plan.path = readPath(*path, problem.model);
  if (plan.path.type == PathType::Line) {
    const Field target = root.member("target");
    plan.target =
        target.vector(m, m == 2 ? "x1, x2 in m" : "x1, x2 in m and the orientation in rad");
    checkReachable(target, problem.model, plan.target);
  } else if (root.optionalMember("target")) {
    warnings.add("target", "ignored: a run along the path ends at the path's end point");
  }
  if (const auto trajectory = root.optionalMember("trajectory"))
    readTrajectory(*trajectory, plan, warnings);
  if (plan.path.type != PathType::Line)
    checkPathStart(root, scenario);

  if (const auto velocity = root.optionalMember("velocity")) {
    velocity->allowOnly({"task_rate", "secondary"});
    VelocityExercise exercise;
    exercise.taskRate = velocity->member("task_rate").vector(m, "one per task coordinate");
    if (const auto secondary = velocity->optionalMember("secondary"))
      exercise.secondary = secondary->vector(n, "one per joint");
    scenario.velocity = std::move(exercise);
  }

  problem.settings = readMethod(root.member("method"), n, m);
  if (const auto obstacles = root.optionalMember("obstacles"))
    for (const Field& obstacle : obstacles->elements(0, kMaxObstacles))
      scenario.obstacles.push_back(readObstacle(obstacle, n));
  if (const auto tasks = root.optionalMember("tasks"))
    for (const Field& task : tasks->elements(0, kMaxTasks))
      scenario.tasks.push_back(readTask(task, n));
  if (const auto cost = root.optionalMember("cost"))
    scenario.cost = readCost(*cost, n);

  if (const auto compare = root.optionalMember("compare"))
    for (const Field& entry : compare->elements(0, kMaxVariants)) {
      entry.allowOnly({"label", "method", "tasks", "cost"});
      ScenarioVariant variant;
      variant.settings = readMethod(entry.member("method"), n, m);
      variant.label = optionalString(entry, "label", methodInfo(variant.settings.method).key);
      if (const auto tasks = entry.optionalMember("tasks")) {
        variant.tasks.emplace();
        for (const Field& task : tasks->elements(0, kMaxTasks))
          variant.tasks->push_back(readTask(task, n));
      }
      if (const auto cost = entry.optionalMember("cost")) {
        // "none" removes the scenario's cost for this variant; an object replaces it.
        variant.replacesCost = true;
        if (cost->json().is_string()) {
          if (cost->string() != "none")
            cost->fail("a variant's cost is an object or \"none\"");
        } else {
          variant.cost = readCost(*cost, n);
        }
      }
      scenario.variants.push_back(std::move(variant));
    }

  crossCheck(root, scenario, n, m, warnings);
  rebuildScenarioProblem(scenario);
  checkTasksAgainstMethod(root, scenario, n, m, warnings);
  if (const auto lesson = root.optionalMember("lesson")) {
    scenario_detail::requireVersion(*lesson, "a lesson", kLessonFormatVersion, version);
    scenario.lesson = scenario_detail::readLesson(*lesson, scenario, n, m, warnings);
  }
  if (const auto live = root.optionalMember("live")) {
    scenario_detail::requireVersion(*live, "a live section", kLiveFormatVersion, version);
    scenario.live = scenario_detail::readLive(*live);
  }
  return scenario;
}

}  // namespace redlab
