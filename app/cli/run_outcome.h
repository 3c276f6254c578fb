#pragma once
/// \file
/// A finished `run`: the scenario as run, the trajectory and the Box2D verdict on it.

#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/motion/integrator_names.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"

namespace redlab::cli {

struct RunOutcome {
  Scenario scenario{};  ///< With the command line's overrides (--steps, --integrator) applied.
  /// The compare variant's label, or empty for the scenario's own method.
  std::string variant{};
  /// Why the variant could not run at all (e.g. the augmented method without n - m task rows);
  /// empty when it ran. A refused outcome has no result.
  std::string refused{};
  TrajectoryResult result{};
  CollisionCheckOptions checkOptions{};
  /// The run's figures (path error, drift, Box2D contacts, SOI steps, limit violations, rates,
  /// sns's task scale, active tasks), summed as it streamed.
  RunReport report{};
};

/// Asked after each recorded instant, once it went to the report and the CSV: false stops the
/// run there (TrajectoryRecording::onStep's cancel, the result then `cancelled`).
using KeepRunning = std::function<bool()>;

/// Runs the scenario, streaming: each step goes to a RunReporter (which checks it with Box2D,
/// default options: against the bodies, and for links inside the surfaces of influence) and to
/// `csv` when given; none is kept, so memory does not grow with N. The result's history holds the
/// last instant only. `keepRunning`, when given, can stop the run early.
RunOutcome runScenario(Scenario scenario, std::ostream* csv = nullptr,
                       const KeepRunning& keepRunning = {});

/// The scenario's own run (with the CSV, when given) and then one run per compare variant of
/// the file (`"compare"`), each streamed as runScenario() does. A run that `keepRunning`
/// stopped is the last to run: the variants after it are listed as refused ("not run").
std::vector<RunOutcome> runScenarioAndVariants(Scenario scenario, std::ostream* csv = nullptr,
                                               const KeepRunning& keepRunning = {});

/// Steps are reported as the book counts them: k = 1 at t = 0, up to N + 1.
inline int bookStep(int column) {
  return column + 1;
}

}  // namespace redlab::cli
