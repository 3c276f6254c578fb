#pragma once
/// \file
/// The machine-readable report of `run --json`: exactly one JSON object.

#include <ostream>
#include <vector>

#include "cli/run_outcome.h"

namespace redlab::cli {

/// Writes one object with the run's answer first ("q_final", "x_final", "target",
/// "residual", "reached", "failed", "message", "steps"); along a path other than a line,
/// "path", "path_gain" and "max_path_error" (max |x_k - x_d(t_k)|), and on a circle or a closed
/// polyline (one cycle) "cycle_postures" (q at steps c N / K + 1) and "cycle_drift" (|q - q_1|
/// there, one norm over all joints in their own units), with the path's end point as "target";
/// "max_joint_rate" (largest |q-dot_i|) and "limit_violation_steps" (steps with a joint outside
/// its limits); then the Box2D verdict
/// ("collision_check", "collisions" = steps with an overlap, "touches", "min_clearance" and
/// where it occurs), the active-task step counts and the scenario's warnings. Steps are the
/// book's k (1 at t = 0); links and obstacles count from 1. Numbers that are not finite (a
/// clearance without obstacles) are null.
void writeRunJsonReport(const RunOutcome& outcome, std::ostream& out);

/// One object as above when the file has no compare variants; else an array of such objects,
/// the scene's first, each with "variant" (null for the scene, else the label); a variant that
/// could not run at all is {"variant": label, "refused": reason}.
void writeRunJsonReports(const std::vector<RunOutcome>& outcomes, std::ostream& out);

}  // namespace redlab::cli
