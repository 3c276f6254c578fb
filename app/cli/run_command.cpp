#include "cli/run_command.h"

#include <cerrno>
#include <cstring>
#include <fstream>
#include <optional>
#include <string>

#include "cli/exit_codes.h"
#include "cli/input_error.h"
#include "cli/run_json_report.h"
#include "cli/run_outcome.h"
#include "cli/run_text_report.h"
#include "cli/scenario_argument.h"
#include "redlab/motion/integrator_names.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"
#include "redlab/text/number_format.h"

namespace redlab::cli {
namespace {

// The scenario format's own bound on N, so --steps cannot start a run of minutes either.
constexpr int kMaxIntervals = kMaxPlanIntervals;

void applyOverrides(const RunOptions& options, Scenario& scenario) {
  if (options.integrator) {
    const std::optional<Integrator> integrator = integratorFromKey(*options.integrator);
    if (!integrator)
      throw InputError("--integrator", "unknown integrator '" + *options.integrator + "' (choose " +
                                           integratorChoices(" or ") + ")");
    scenario.plan.integrator = *integrator;
  }
  if (options.steps) {
    if (*options.steps < 1 || *options.steps > kMaxIntervals)
      throw InputError("--steps", "must be a whole number from 1 to " +
                                      std::to_string(kMaxIntervals) + ", got " +
                                      std::to_string(*options.steps));
    scenario.plan.intervals = *options.steps;
    const TrajectoryPath& path = scenario.plan.path;
    if (path.type == PathType::Circle) {
      const std::string problem = cyclesMultipleProblem(scenario.plan.intervals, path.cycles);
      if (!problem.empty())
        throw InputError("--steps", problem);
    }
    // Along a path alpha is not used.
    if (path.type == PathType::Line && scenario.plan.deceleration > scenario.plan.intervals)
      throw InputError("--steps", "N = " + std::to_string(scenario.plan.intervals) +
                                      " is below the scenario's deceleration alpha = " +
                                      formatNumber(scenario.plan.deceleration) +
                                      "; Eq. 2.69 needs alpha <= N");
  }
}

// Opened before the run, so that a path that cannot be written is reported at once rather
// than after the work.
std::optional<std::ofstream> openCsv(const RunOptions& options) {
  if (!options.csv)
    return std::nullopt;
  std::optional<std::ofstream> file(std::in_place, *options.csv);
  if (!*file)
    throw InputError("--csv", "cannot write '" + *options.csv + "': " + std::strerror(errno));
  return file;
}

}  // namespace

std::string integratorChoices(const std::string& separator) {
  std::string choices;
  for (const IntegratorName& name : integratorCatalogue())
    choices += (choices.empty() ? "" : separator) + name.key;
  return choices;
}

int runRunCommand(const RunOptions& options, std::ostream& out, std::ostream& err) {
  Scenario scenario = loadScenarioArgument(options.scenario);
  applyOverrides(options, scenario);
  std::optional<std::ofstream> csv = openCsv(options);

  const std::vector<RunOutcome> outcomes =
      runScenarioAndVariants(std::move(scenario), csv ? &*csv : nullptr);
  if (csv) {
    csv->close();
    if (!*csv)
      throw InputError("--csv", "writing '" + *options.csv + "' failed");
  }
  if (options.json)
    writeRunJsonReports(outcomes, out);
  else
    writeRunTextReports(outcomes, out);
  // Exit 3 when any run failed, the scene's or a variant's; stderr says which.
  bool anyFailed = false;
  for (const RunOutcome& outcome : outcomes) {
    if (!outcome.refused.empty() || !outcome.result.failed)
      continue;
    anyFailed = true;
    err << "redundancy-cli: "
        << (outcome.variant.empty() ? "the method" : "variant '" + outcome.variant + "'")
        << " failed; the run stopped at " << outcome.result.message << '\n';
  }
  if (anyFailed)
    return kExitMethodFailed;
  return kExitOk;
}

}  // namespace redlab::cli
