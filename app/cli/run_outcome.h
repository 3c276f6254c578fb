#pragma once
/// \file
/// A finished `run`: the scenario as run, the trajectory and the Box2D verdict on it.

#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/motion/integrator_names.h"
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
  /// Box2D against the obstacles' bodies: the contacts.
  RunCollisionSummary collisions{};
  /// Steps with a link's line inside some surface of influence r_o (no collision: where the
  /// avoidance task acts).
  int soiSteps{0};
  /// Every additional task with the number of recorded steps in which it had an active row.
  std::vector<std::pair<std::string, int>> activeTaskSteps{};
  /// Largest |q-dot_i| over the run (rad/s or m/s), for the side-by-side line of compare files.
  double largestJointRate{0.0};
  /// A path other than a line: the largest |x_k - x_d(t_k)| over the recorded steps (m).
  double maxPathError{0.0};
  /// A circle: q at the end of each cycle the run completed (step k = c N / K + 1) ...
  std::vector<Eigen::VectorXd> cyclePostures{};
  /// ... and there |q - q_1| (joint units as they are): how far the joints failed to return.
  std::vector<double> cycleDrift{};
  /// sns only (recordsSaturation()): the task scale and saturated joints over the steps.
  std::optional<SaturationTally> saturation{};
};

/// Runs the scenario, streaming: each step is checked with Box2D as it comes (default options:
/// against the bodies), and for links inside the surfaces of influence, and written to `csv`
/// when given; none is kept, so memory does not grow with N. The result's history holds the
/// last instant only.
RunOutcome runScenario(Scenario scenario, std::ostream* csv = nullptr);

/// The scenario's own run (with the CSV, when given) and then one run per compare variant of
/// the file (`"compare"`), each streamed as runScenario() does.
std::vector<RunOutcome> runScenarioAndVariants(Scenario scenario, std::ostream* csv = nullptr);

/// Steps are reported as the book counts them: k = 1 at t = 0, up to N + 1.
inline int bookStep(int column) {
  return column + 1;
}

}  // namespace redlab::cli
