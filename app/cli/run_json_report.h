#pragma once
/// \file
/// The machine-readable report of `run --json`: exactly one JSON object.

#include <ostream>

#include "cli/run_outcome.h"

namespace redlab::cli {

/// Writes one object with the run's answer first ("q_final", "x_final", "target",
/// "residual", "reached", "failed", "message", "steps"), then the Box2D verdict
/// ("collision_check", "collisions" = steps with an overlap, "touches", "min_clearance" and
/// where it occurs), the active-task step counts and the scenario's warnings. Steps are the
/// book's k (1 at t = 0); links and obstacles count from 1. Numbers that are not finite (a
/// clearance without obstacles) are null.
void writeRunJsonReport(const RunOutcome& outcome, std::ostream& out);

}  // namespace redlab::cli
