#include "cli/run_outcome.h"

#include <algorithm>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>

#include "redlab/motion/trajectory_csv.h"

namespace redlab::cli {

RunOutcome runScenario(Scenario scenario, std::ostream* csv) {
  RunOutcome outcome;
  outcome.scenario = std::move(scenario);
  const Scenario& s = outcome.scenario;
  const ArmModel& model = s.problem.model;
  const bool anyObstacle = !s.obstacles.empty();
  RunCollisionMonitor bodies(model, s.obstacles, outcome.checkOptions);
  RunCollisionMonitor insideSoi(model, s.obstacles, CollisionCheckOptions::linkLineVersusSoi());
  std::optional<TrajectoryCsvWriter> writer;
  if (csv)
    writer.emplace(model, s.problem.space, *csv, recordsSaturation(s.problem));
  const std::size_t tasks = std::min<std::size_t>(s.problem.tasks.size(), 32);
  std::vector<int> activeSteps(tasks, 0);

  // Along a circle every cycle ends on a step (N is a multiple of K): record q there.
  const TrajectoryPath& path = s.plan.path;
  const bool alongPath = path.type != PathType::Line;
  const int cycleSteps =
      path.type == PathType::Circle ? s.plan.intervals / std::max(path.cycles, 1) : 0;

  if (recordsSaturation(s.problem))
    outcome.saturation.emplace().saturatedSteps.assign(static_cast<std::size_t>(model.dof()), 0);

  TrajectoryRecording recording;
  recording.keepEveryStep = false;
  recording.onStep = [&](const TrajectoryHistory& history, int column, int index) {
    if (outcome.saturation)
      outcome.saturation->add(history, column);
    if (alongPath)
      outcome.maxPathError = std::max(outcome.maxPathError, history.pathDeviation(column));
    if (cycleSteps > 0 && index > 0 && index % cycleSteps == 0) {
      outcome.cyclePostures.push_back(history.q().col(column));
      outcome.cycleDrift.push_back((history.q().col(column) - s.plan.initialPosture).norm());
    }
    if (anyObstacle) {
      const double time = history.time(column);
      bodies.add(index, time, history.q().col(column));
      insideSoi.add(index, time, history.q().col(column));
    }
    const std::uint32_t bits = history.activeTaskBits(column);
    for (std::size_t i = 0; i < tasks; ++i)
      activeSteps[i] += (bits & (1u << i)) != 0 ? 1 : 0;
    outcome.largestJointRate =
        std::max(outcome.largestJointRate, history.jointRates().col(column).cwiseAbs().maxCoeff());
    if (writer)
      writer->writeRow(history, column);
    return true;
  };
  outcome.result = runTrajectory(s.problem, s.plan, s.obstacles, recording);
  outcome.collisions = bodies.summary();
  outcome.soiSteps = insideSoi.summary().collidingSteps;
  for (std::size_t i = 0; i < s.problem.tasks.size(); ++i)
    outcome.activeTaskSteps.emplace_back(s.problem.tasks[i]->name(),
                                         i < tasks ? activeSteps[i] : 0);
  return outcome;
}

std::vector<RunOutcome> runScenarioAndVariants(Scenario scenario, std::ostream* csv) {
  std::vector<ScenarioVariant> variants = std::move(scenario.variants);
  scenario.variants.clear();
  std::vector<RunOutcome> outcomes;
  outcomes.reserve(variants.size() + 1);
  // Each variant runs on the scene's plan and obstacles, as compare mode in the app does.
  std::vector<Scenario> variantScenarios;
  for (const ScenarioVariant& variant : variants) {
    Scenario copy = scenario;
    copy.problem = variantProblem(scenario, variant);
    copy.warnings.clear();  // the file's warnings are the scene's report's
    variantScenarios.push_back(std::move(copy));
  }
  outcomes.push_back(runScenario(std::move(scenario), csv));
  for (std::size_t i = 0; i < variants.size(); ++i) {
    try {
      outcomes.push_back(runScenario(std::move(variantScenarios[i])));
    } catch (const std::invalid_argument& error) {
      RunOutcome refused;
      refused.refused = error.what();
      outcomes.push_back(std::move(refused));
    }
    outcomes.back().variant = variants[i].label;
  }
  return outcomes;
}

}  // namespace redlab::cli
