#include "cli/run_outcome.h"

#include <utility>

namespace redlab::cli {

RunOutcome runScenario(Scenario scenario) {
  RunOutcome outcome;
  outcome.scenario = std::move(scenario);
  const Scenario& s = outcome.scenario;
  outcome.result = runTrajectory(s);
  outcome.collisions =
      checkTrajectory(s.problem.model, outcome.result, s.obstacles, outcome.checkOptions);
  outcome.soiSteps = stepsInsideSurfaceOfInfluence(s.problem.model, outcome.result, s.obstacles);
  const TrajectoryHistory& history = outcome.result.history;
  for (std::size_t i = 0; i < history.taskNames.size(); ++i) {
    int steps = 0;
    for (std::uint32_t bits : history.activeTasks)
      steps += i < 32 && (bits & (1u << i)) != 0;
    outcome.activeTaskSteps.emplace_back(history.taskNames[i], steps);
  }
  return outcome;
}

}  // namespace redlab::cli
