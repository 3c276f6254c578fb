#include "cli/run_outcome.h"

#include <optional>
#include <stdexcept>
#include <utility>

#include "redlab/motion/trajectory_csv.h"

namespace redlab::cli {

RunOutcome runScenario(Scenario scenario, std::ostream* csv, const KeepRunning& keepRunning) {
  RunOutcome outcome;
  outcome.scenario = std::move(scenario);
  const Scenario& s = outcome.scenario;
  std::optional<TrajectoryCsvWriter> writer;
  if (csv)
    writer.emplace(s.problem.model, s.problem.space, *csv, recordsSaturation(s.problem));
  RunReporter reporter(s.problem, s.plan, s.obstacles, outcome.checkOptions);
  TrajectoryRecording recording;
  recording.keepEveryStep = false;
  recording.onStep = [&](const TrajectoryHistory& history, int column, int index) {
    reporter.add(history, column, index);
    if (writer)
      writer->writeRow(history, column);
    return !keepRunning || keepRunning();
  };
  outcome.result = runTrajectory(s.problem, s.plan, s.obstacles, recording);
  outcome.report = reporter.finish(outcome.result);
  return outcome;
}

std::vector<RunOutcome> runScenarioAndVariants(Scenario scenario, std::ostream* csv,
                                               const KeepRunning& keepRunning) {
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
  outcomes.push_back(runScenario(std::move(scenario), csv, keepRunning));
  bool stopped = outcomes.back().result.cancelled;
  for (std::size_t i = 0; i < variants.size(); ++i) {
    RunOutcome notRun;
    try {
      // A variant after a stopped run is listed as not run, so the reports keep their shape.
      if (stopped)
        notRun.refused = "not run: the command was stopped before it";
      outcomes.push_back(stopped
                             ? std::move(notRun)
                             : runScenario(std::move(variantScenarios[i]), nullptr, keepRunning));
    } catch (const std::invalid_argument& error) {
      notRun.refused = error.what();
      outcomes.push_back(std::move(notRun));
    }
    outcomes.back().variant = variants[i].label;
    stopped = stopped || outcomes.back().result.cancelled;
  }
  return outcomes;
}

}  // namespace redlab::cli
