#pragma once
/// \file
/// The text summary of `run`: what was run, where the arm ended, whether it reached the
/// target, what the Box2D check found, which tasks acted, and the scenario's warnings.

#include <ostream>
#include <string>
#include <vector>

#include "cli/run_outcome.h"

namespace redlab::cli {

void writeRunTextReport(const RunOutcome& outcome, std::ostream& out);

/// The scene's report, then one per compare variant under a heading ("Variant 1 of 2: DLS
/// lambda 0.1"), then one line per run side by side. With no variants, writeRunTextReport().
void writeRunTextReports(const std::vector<RunOutcome>& outcomes, std::ostream& out);

/// One line saying what the collision check builds, e.g. "capsule links 0.02 m thick against
/// each obstacle's body (obstacle 1: 0.13 m, by default from r_o = 0.15 m)".
std::string describeCheckOptions(const CollisionCheckOptions& options,
                                 const std::vector<Obstacle>& obstacles);

}  // namespace redlab::cli
