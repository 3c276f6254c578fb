#pragma once
/// \file
/// The `run` command: a whole position-level trajectory (Sec. 2.3) from a scenario file, with
/// the Box2D check of every recorded step.

#include <ostream>
#include <string>

#include "cli/run_context.h"
#include "cli/run_options.h"

namespace redlab::cli {

/// Loads the scenario, applies --steps and --integrator, runs it, checks it, writes --csv and
/// reports (text or JSON; on stderr when the CSV takes standard output). Returns kExitOk, also
/// for a run that ends short of the target (the report says so), or kExitMethodFailed when the
/// method failed and the run stopped early. Throws ScenarioError or InputError for bad input,
/// before anything is printed or run, and OutputError when the CSV could not be written (the
/// file that was there is kept). A long run says how long it will take (RunProgress); Ctrl+C,
/// SIGTERM or SIGHUP stops it at the next step, prints the report so far and returns
/// exitCodeForSignal(), with no CSV written. Installs StopOnSignals and uses
/// processRunContext().
int runRunCommand(const RunOptions& options, std::ostream& out, std::ostream& err);

/// The same with the process's context given: tests pass their clock, thresholds, free space
/// and stop flag. Installs no signal handler.
int runRunCommand(const RunOptions& options, std::ostream& out, std::ostream& err,
                  const RunContext& context);

/// The words --integrator takes, joined by `separator`: "euler or rk4" for a message,
/// "euler|rk4" for the help.
std::string integratorChoices(const std::string& separator);

}  // namespace redlab::cli
