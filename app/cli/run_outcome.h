#pragma once
/// \file
/// A finished `run`: the scenario as run, the trajectory and the Box2D verdict on it.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "redlab/collision_check.h"
#include "redlab/integrator_names.h"
#include "redlab/scenario.h"
#include "redlab/trajectory.h"

namespace redlab::cli {

struct RunOutcome {
  Scenario scenario{};  ///< With the command line's overrides (--steps, --integrator) applied.
  TrajectoryResult result{};
  CollisionCheckOptions checkOptions{};
  /// Box2D against the obstacles' bodies: the contacts.
  RunCollisionSummary collisions{};
  /// Steps with a link's line inside some surface of influence r_o (no collision: where the
  /// avoidance task acts).
  int soiSteps{0};
  /// Every additional task with the number of recorded steps in which it had an active row.
  std::vector<std::pair<std::string, int>> activeTaskSteps{};
};

/// Runs the scenario, streaming: each step is checked with Box2D as it comes (default options:
/// against the bodies), and for links inside the surfaces of influence, and written to `csv`
/// when given; none is kept, so memory does not grow with N. The result's history holds the
/// last instant only.
RunOutcome runScenario(Scenario scenario, std::ostream* csv = nullptr);

/// Steps are reported as the book counts them: k = 1 at t = 0, up to N + 1.
inline int bookStep(int column) {
  return column + 1;
}

}  // namespace redlab::cli
