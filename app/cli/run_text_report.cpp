#include "cli/run_text_report.h"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "cli/rate_units.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/text/matrix_text.h"

namespace redlab::cli {
namespace {

// First touches listed one per line; a grazing run can have many episodes.
constexpr std::size_t kTouchesShown = 5;

// Labels are padded to one width so the values line up; an empty label continues the list
// of the line above.
void writeLabel(std::ostream& out, const std::string& label) {
  constexpr std::size_t kWidth = 17;
  const std::string text = label.empty() ? "" : label + ":";
  out << text << std::string(kWidth > text.size() ? kWidth - text.size() : 1, ' ');
}

std::string atStep(int column, double time) {
  return "step " + std::to_string(bookStep(column)) + " (t = " + formatNumber(time) + " s)";
}

void writeSetup(const RunOutcome& outcome, std::ostream& out) {
  const Scenario& s = outcome.scenario;
  const RedundancyProblem& problem = s.problem;
  const int m = taskDimension(problem.space);
  out << s.title << '\n';
  writeLabel(out, "Scenario");
  out << s.name << " (" << s.source << ")\n";
  writeLabel(out, "Arm");
  out << (problem.model.name.empty() ? "custom" : problem.model.name)
      << " (n = " << problem.model.dof() << "), task "
      << (problem.space == TaskSpace::Position ? "position" : "pose") << " (m = " << m << ")\n";
  const MethodInfo& info = methodInfo(problem.settings.method);
  writeLabel(out, "Method");
  out << info.key << ": " << info.title << ", " << info.equations << '\n';
  writeLabel(out, "Plan");
  const TrajectoryPath& path = s.plan.path;
  if (path.type == PathType::Line) {
    out << "T = " << formatNumber(s.plan.period) << " s, N = " << s.plan.intervals
        << ", alpha = " << formatNumber(s.plan.deceleration) << ", "
        << integratorKey(s.plan.integrator) << " integration\n";
    return;
  }
  // Along a path alpha is not used; K_p is.
  out << "T = " << formatNumber(s.plan.period) << " s, N = " << s.plan.intervals
      << ", K_p = " << formatNumber(s.plan.pathGain) << " 1/s, " << integratorKey(s.plan.integrator)
      << " integration\n";
  writeLabel(out, "Path");
  if (path.type == PathType::Polyline)
    out << "polyline through " << path.points.size()
        << (path.points.size() == 1 ? " point" : " points") << " after x_1\n";
  else
    out << "circle around (" << formatNumber(path.centre.x()) << ", "
        << formatNumber(path.centre.y()) << ") m, " << path.cycles
        << (path.cycles == 1 ? " cycle " : " cycles ") << circleDirectionKey(path.direction)
        << '\n';
}

// Along a path: how closely it was followed and, on a circle, how far the joints drifted.
void writePathFigures(const RunOutcome& outcome, std::ostream& out) {
  const Scenario& s = outcome.scenario;
  if (s.plan.path.type == PathType::Line)
    return;
  writeLabel(out, "Max path error");
  out << formatNumber(outcome.report.maxPathError) << " m (max |x_k - x_d(t_k)|)\n";
  if (s.plan.path.type != PathType::Circle)
    return;
  const std::vector<std::string> units = jointPositionUnits(s.problem.model);
  const RunReport& report = outcome.report;
  for (std::size_t c = 0; c < report.cyclePostures.size(); ++c) {
    writeLabel(out, c == 0 ? "Cycle ends" : "");
    out << "cycle " << c + 1 << ": drift " << formatNumber(report.cycleDrift[c]) << ", "
        << namedValues("q", report.cyclePostures[c], units) << '\n';
  }
  if (report.cyclePostures.empty()) {
    writeLabel(out, "Cycle ends");
    out << "none (the run stopped before the first cycle ended)\n";
  }
}

void writeEndPoint(const RunOutcome& outcome, std::ostream& out) {
  const Scenario& s = outcome.scenario;
  const TrajectoryResult& result = outcome.result;
  const std::vector<std::string> taskUnits = taskPositionUnits(s.problem.space);
  writeLabel(out, "Steps");
  out << result.recordedSteps << " recorded (N + 1 = " << s.plan.intervals + 1 << ")\n";
  writeLabel(out, "Final q");
  out << namedValues("q", result.finalPosture(), jointPositionUnits(s.problem.model)) << '\n';
  writeLabel(out, "Final x");
  out << namedValues("x", result.finalTaskPosition(), taskUnits) << '\n';
  writeLabel(out, "Target");
  if (s.plan.path.type == PathType::Line)
    out << namedValues("x", s.plan.target, taskUnits) << '\n';
  else
    out << namedValues("x", Eigen::VectorXd(result.goal), taskUnits) << " (the path's end point)\n";
  writeLabel(out, "Residual");
  out << formatNumber(result.residual) << " m (|x - x^d| over x1, x2; tolerance "
      << formatNumber(s.plan.reachTolerance) << " m)\n";
  writeLabel(out, "Reached");
  if (result.diverged)
    out << "no: the run " << result.message << '\n';
  else if (result.failed)
    out << "no: the method failed and the run stopped at " << result.message << '\n';
  else if (result.cancelled)
    out << "no: " << result.message << '\n';
  else if (result.reachedTarget)
    out << "yes\n";
  else
    out << "NO: the end-effector stopped " << formatNumber(result.residual)
        << " m from the target after " << s.plan.intervals << " steps\n";
}

// sns: the task scale over the run and the joints its box held.
void writeSaturation(const RunOutcome& outcome, std::ostream& out) {
  if (!outcome.report.saturation)
    return;
  const SaturationTally& tally = *outcome.report.saturation;
  writeLabel(out, "Task scale");
  out << "min s = " << formatNumber(tally.minTaskScale) << "; " << tally.scaledSteps << " of "
      << outcome.result.recordedSteps << " steps slowed (s < 1, J q-dot = s x-dot)\n";
  writeLabel(out, "Saturated");
  bool any = false;
  for (std::size_t i = 0; i < tally.saturatedSteps.size(); ++i) {
    const int steps = tally.saturatedSteps[i];
    if (steps == 0)
      continue;
    out << (any ? ", " : "") << "q" << i + 1 << " in " << steps
        << (steps == 1 ? " step" : " steps");
    any = true;
  }
  out << (any ? "" : "none (every rate stayed inside its bound)") << '\n';
}

void writeCollisions(const RunOutcome& outcome, std::ostream& out) {
  const RunCollisionSummary& c = outcome.report.contacts;
  const TrajectoryResult& result = outcome.result;
  writeLabel(out, "Collision check");
  if (outcome.scenario.obstacles.empty()) {
    out << "none (the scenario has no obstacles)\n";
    return;
  }
  out << "Box2D, " << describeCheckOptions(outcome.checkOptions, outcome.scenario.obstacles)
      << '\n';
  const std::string steps = " of " + std::to_string(result.recordedSteps) + " steps";
  writeLabel(out, "Body contacts");
  out << c.collidingSteps << steps << " with a link touching an obstacle's body\n";
  for (std::size_t i = 0; i < c.touches.size() && i < kTouchesShown; ++i) {
    const RunCollisionSummary::Touch& touch = c.touches[i];
    writeLabel(out, i == 0 ? "First touches" : "");
    out << "link " << touch.link + 1 << " / obstacle " << touch.obstacle + 1 << " at "
        << atStep(touch.step, touch.time) << '\n';
  }
  const std::size_t touchCount = static_cast<std::size_t>(c.touchCount);
  if (touchCount > kTouchesShown) {
    writeLabel(out, "");
    out << "... and " << touchCount - kTouchesShown << " more\n";
  }
  writeLabel(out, "Min clearance");
  if (c.minClearanceStep < 0)
    out << "none (nothing was checked)\n";
  else
    out << formatFixed(c.minClearance) << " m between a link and a body at "
        << atStep(c.minClearanceStep, c.minClearanceTime) << '\n';
  writeLabel(out, "Inside the SOI");
  out << outcome.report.soiSteps << steps
      << " with a link inside a surface of influence r_o (where avoidance acts; not a contact)\n";
}

void writeTasksAndWarnings(const RunOutcome& outcome, std::ostream& out) {
  writeLabel(out, "Active tasks");
  const std::vector<std::pair<std::string, int>>& active = outcome.report.activeTaskSteps;
  if (active.empty())
    out << "none (no additional tasks)\n";
  for (std::size_t i = 0; i < active.size(); ++i) {
    if (i > 0)
      writeLabel(out, "");
    const auto& [name, steps] = active[i];
    out << name << " in " << steps << " of " << outcome.result.recordedSteps << " steps\n";
  }
  const std::vector<std::string>& warnings = outcome.scenario.warnings;
  writeLabel(out, "Warnings");
  if (warnings.empty())
    out << "none\n";
  for (std::size_t i = 0; i < warnings.size(); ++i) {
    if (i > 0)
      writeLabel(out, "");
    out << warnings[i] << '\n';
  }
}

}  // namespace

std::string describeCheckOptions(const CollisionCheckOptions& options,
                                 const std::vector<Obstacle>& obstacles) {
  std::string text = options.shape == LinkShape::Capsule ? "capsule" : "thin-box";
  text += " links " + formatNumber(options.linkThickness) + " m thick against ";
  if (options.obstacleDisc == ObstacleDisc::SurfaceOfInfluence)
    return text + "discs of radius r_o (each obstacle's surface of influence)";
  text += "each obstacle's body";
  const auto clause = [](const Obstacle& obstacle) {
    return formatNumber(obstacle.effectiveBodyRadius()) + " m, " +
           (obstacle.bodyRadius ? std::string("its body_radius")
                                : "by default from r_o = " + formatNumber(obstacle.radius) + " m");
  };
  // Many obstacles of one kind in one clause, so that a scene of 64 keeps the line short.
  const bool alike = obstacles.size() > 1 &&
                     std::all_of(obstacles.begin(), obstacles.end(), [&](const Obstacle& o) {
                       return clause(o) == clause(obstacles.front());
                     });
  if (alike)
    return text + " (all " + std::to_string(obstacles.size()) + ": " + clause(obstacles.front()) +
           ")";
  constexpr std::size_t kListed = 5;
  for (std::size_t i = 0; i < obstacles.size() && i < kListed; ++i)
    text += (i == 0 ? " (" : "; ") + std::string("obstacle ") + std::to_string(i + 1) + ": " +
            clause(obstacles[i]);
  if (obstacles.size() > kListed)
    text += "; and " + std::to_string(obstacles.size() - kListed) + " more";
  return obstacles.empty() ? text : text + ")";
}

void writeRunTextReport(const RunOutcome& outcome, std::ostream& out) {
  writeSetup(outcome, out);
  writeEndPoint(outcome, out);
  writePathFigures(outcome, out);
  writeSaturation(outcome, out);
  writeCollisions(outcome, out);
  writeTasksAndWarnings(outcome, out);
}

void writeRunTextReports(const std::vector<RunOutcome>& outcomes, std::ostream& out) {
  if (outcomes.empty())
    return;
  writeRunTextReport(outcomes.front(), out);
  if (outcomes.size() == 1)
    return;
  const std::size_t variants = outcomes.size() - 1;
  for (std::size_t i = 1; i < outcomes.size(); ++i) {
    const RunOutcome& outcome = outcomes[i];
    out << "\nVariant " << i << " of " << variants << ": " << outcome.variant << '\n';
    if (!outcome.refused.empty()) {
      writeLabel(out, "Refused");
      out << outcome.refused << '\n';
      continue;
    }
    writeRunTextReport(outcome, out);
  }
  // Side by side, the figures a lecture compares the methods by.
  out << "\nCompared (final error, largest |q-dot_i|, body contacts):\n";
  for (std::size_t i = 0; i < outcomes.size(); ++i) {
    const RunOutcome& outcome = outcomes[i];
    writeLabel(out, i == 0 ? "Scene" : "Variant " + std::to_string(i));
    if (!outcome.refused.empty()) {
      out << outcome.variant << ": refused\n";
      continue;
    }
    const std::string label =
        i == 0 ? std::string(methodInfo(outcome.scenario.problem.settings.method).key)
               : outcome.variant;
    const RunReport& report = outcome.report;
    out << label << ": " << formatNumber(report.endError) << " m, "
        << formatNumber(report.maxJointRate) << ", " << report.contacts.collidingSteps;
    // The text shows a circle's cycles (a closed polyline's drift is in --json).
    if (outcome.scenario.plan.path.type == PathType::Circle && !report.cycleDrift.empty())
      out << ", drift after cycle " << report.cycleDrift.size() << ": "
          << formatNumber(report.cycleDrift.back());
    out << (outcome.result.diverged ? " (the run diverged)"
            : outcome.result.failed ? " (the method failed)"
                                    : "")
        << '\n';
  }
}

}  // namespace redlab::cli
