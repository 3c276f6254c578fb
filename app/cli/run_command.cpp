#include "cli/run_command.h"

#include <optional>
#include <string>
#include <vector>

#include "cli/cli_app.h"
#include "cli/exit_codes.h"
#include "cli/input_error.h"
#include "cli/output_file.h"
#include "cli/run_csv_output.h"
#include "cli/run_json_report.h"
#include "cli/run_outcome.h"
#include "cli/run_progress.h"
#include "cli/run_text_report.h"
#include "cli/scenario_argument.h"
#include "cli/stop_signals.h"
#include "redlab/motion/integrator_names.h"
#include "redlab/motion/path_gain_stability.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"
#include "redlab/text/message_text.h"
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
  // The file's K_p dt was checked when it was read; a new N or integrator moves it.
  if (const std::string problem = pathGainProblem(scenario.plan); !problem.empty())
    throw InputError(options.steps ? "--steps" : "--integrator", problem);
}

// The recorded instants of every run the command makes: the scene's and each variant's.
long long totalRunSteps(const Scenario& scenario) {
  return (static_cast<long long>(scenario.plan.intervals) + 1) *
         (1 + static_cast<long long>(scenario.variants.size()));
}

int stopSignal(const RunContext& context) {
  return context.stopSignal ? static_cast<int>(*context.stopSignal) : 0;
}

// A run that a signal stopped: the report so far, marked where it stopped, and no CSV
// (a file that was there stays as it was). Returns the exit code 128 + the signal.
int reportStoppedRun(std::vector<RunOutcome>& outcomes, int signal, const RunOptions& options,
                     std::optional<OutputFile>& csv, std::ostream& report, std::ostream& err) {
  std::string where = "after the last step";
  for (RunOutcome& outcome : outcomes) {
    if (!outcome.result.cancelled)
      continue;
    where = "at step " + std::to_string(outcome.result.recordedSteps) +
            (outcome.variant.empty() ? "" : " of variant '" + outcome.variant + "'");
    outcome.result.message =
        "stopped at step " + std::to_string(outcome.result.recordedSteps) + " by the user";
    outcome.report.message = outcome.result.message;
  }
  const bool toFile = csv && csv->replacesFile();
  if (csv)
    csv->discard();
  if (options.json)
    writeRunJsonReports(outcomes, report);
  else
    writeRunTextReports(outcomes, report);
  err << kProgram << ": stopped " << where << " by the user (" << signalName(signal) << ")"
      << (toFile ? "; '" + *options.csv + "' was not written (what was there is kept)"
                 : std::string())
      << '\n';
  return exitCodeForSignal(signal);
}

}  // namespace

std::string integratorChoices(const std::string& separator) {
  std::string choices;
  for (const IntegratorName& name : integratorCatalogue())
    choices += (choices.empty() ? "" : separator) + name.key;
  return choices;
}

int runRunCommand(const RunOptions& options, std::ostream& out, std::ostream& err) {
  const StopOnSignals stopOnSignals;
  return runRunCommand(options, out, err, processRunContext(err));
}

int runRunCommand(const RunOptions& options, std::ostream& out, std::ostream& err,
                  const RunContext& context) {
  Scenario scenario = loadScenarioArgument(options.scenario);
  applyOverrides(options, scenario);
  std::optional<OutputFile> csv = openRunCsv(options, scenario, context, out);
  // A CSV on standard output is piped on alone; the report goes to stderr then.
  std::ostream& report = csv && csv->isStandardOutput() ? err : out;

  RunProgress progress(
      totalRunSteps(scenario),
      csv ? std::optional<std::uintmax_t>(projectedRunCsvBytes(scenario)) : std::nullopt,
      csv && csv->isStandardOutput() ? "standard output" : options.csv.value_or(""),
      context.progress, context.now, err);
  // A failed write stops the run: the rest of it could not be kept anyway.
  const KeepRunning keepRunning = [&] {
    progress.step();
    return stopSignal(context) == 0 && !(csv && csv->failed());
  };
  std::vector<RunOutcome> outcomes =
      runScenarioAndVariants(std::move(scenario), csv ? &csv->stream() : nullptr, keepRunning);
  progress.finish();
  if (const int signal = stopSignal(context))
    return reportStoppedRun(outcomes, signal, options, csv, report, err);
  // The CSV of a run that failed is a part of one: it replaces nothing.
  const bool sceneFailed = outcomes.front().result.failed;
  if (csv && !sceneFailed)
    csv->commit();  // throws OutputError with the cause; the old file is kept
  if (options.json)
    writeRunJsonReports(outcomes, report);
  else
    writeRunTextReports(outcomes, report);
  // Exit 3 when any run failed, the scene's or a variant's; stderr says which.
  bool anyFailed = false;
  for (const RunOutcome& outcome : outcomes) {
    if (!outcome.refused.empty() || !outcome.result.failed)
      continue;
    anyFailed = true;
    const std::string who =
        outcome.variant.empty() ? "the method" : "variant '" + outcome.variant + "'";
    // A divergence is the plan's, not the method's: "the run diverged at step k: why".
    err << "redundancy-cli: "
        << (outcome.result.diverged ? (outcome.variant.empty() ? "" : who + ": ") + "the run "
                                    : who + " failed; the run stopped at ")
        << singleLine(outcome.result.message) << '\n';
  }
  if (csv && sceneFailed) {
    const bool toFile = csv->replacesFile();
    csv->discard();
    if (toFile)
      err << kProgram << ": '" << *options.csv
          << "' was not written: the run failed (what was there is kept)\n";
  }
  if (anyFailed)
    return kExitMethodFailed;
  return kExitOk;
}

}  // namespace redlab::cli
