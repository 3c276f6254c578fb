// LabSession, planning: a run of Sec. 2.3 from the start posture to the target, prepared as a
// PlanJob, run in the call or handed out (PlanHandOff), and installed as the planned run with
// its report and summary when its outcome comes back.

#include <exception>
#include <string>
#include <utility>

#include "redlab/session/lab_defaults.h"
#include "redlab/session/lab_session.h"

namespace redlab {

std::string LabSession::planTrajectory() {
  return runPlan(false);
}

std::string LabSession::runPlan(bool keepCursor) {
  invalidatePlanning();  // an older job in flight is superseded by this one
  PlanJob job = preparePlan(keepCursor);
  if (!handOff_.takes(job))
    return acceptPlan(runPlanJob(job));
  try {
    // The checks that need no run answer at once, as they do for a run made in the call.
    checkPlan(job.problem, job.plan);
    checkHistoryBudget(job.problem, job.plan, job.obstacles, kHistoryBudgetBytes);
  } catch (const std::exception& error) {
    setStatus(std::string("No trajectory: ") + error.what(), true);
    return error.what();
  }
  const long long steps = job.totalSteps();
  handOff_.handOut(std::move(job));
  changes_ |= kPlanningChanged;
  setStatus("Planning " + std::to_string(steps) + " steps...", false);
  statusDescribesPlanning_ = true;
  return {};
}

void LabSession::setPlanRunner(std::function<void(PlanJob)> runner, long long handOverFromSteps) {
  handOff_.setRunner(std::move(runner), handOverFromSteps);
}

PlanJob LabSession::preparePlan(bool keepCursor) const {
  PlanJob job;
  job.problem = scenario().problem;
  // The scene's own plan: from its start posture at t = 0 to its planned target, never from
  // wherever the live sandbox left the arm.
  job.plan = scenario().plan;
  job.obstacles = obstacles();
  if (!compare_.empty()) {
    // The scene's run and every ghost's come from the same comparison the CLI and the tests
    // use, so the table's figures are the core's.
    job.variants.push_back(
        {std::string("scene: ") + methodInfo(settings().method).key, scenario().problem});
    for (const GhostArm& ghost : ghosts())
      job.variants.push_back({ghost.label, ghost.problem});
  }
  job.collisionOptions = labCollisionOptions();
  job.keepCursor = keepCursor;
  job.generation = handOff_.generation();
  return job;
}

std::string LabSession::acceptPlan(PlanOutcome outcome) {
  if (outcome.generation != handOff_.generation())
    return "the scene changed while the run was planned: that run was dropped";
  if (handOff_.arrived())
    changes_ |= kPlanningChanged;
  if (outcome.cancelled) {
    setStatus("Planning cancelled", false);
    return "planning cancelled";
  }
  if (!outcome.error.empty()) {
    setStatus("No trajectory: " + outcome.error, true);
    return outcome.error;
  }
  if (outcome.run.size() == 0) {
    setStatus("No trajectory: the method failed at the first step", true);
    return "the method failed at the first step";
  }
  if (!outcome.rows.empty()) {
    // The job had the scene's variant first, then one per ghost, as the ghosts are now: the
    // generation would have changed with them.
    if (!compare_.installRuns(outcome.rows, outcome.variantRuns))
      return "the compare variants changed while the run was planned: that run was dropped";
    changes_ |= kComparisonChanged;
  }
  const bool modeChanges = mode() != RunMode::Trajectory;
  run_.install(std::move(outcome.run), std::move(outcome.report), outcome.plan, outcome.keepCursor);
  scene_.mode = RunMode::Trajectory;
  showRunSummary();
  refreshDerived();
  changes_ |= kTrajectoryChanged | kCursorChanged | kFrameChanged;
  if (modeChanges)
    changes_ |= kModeChanged;
  return {};
}

void LabSession::cancelPlanning() {
  if (!planning())
    return;
  invalidatePlanning();
  setStatus("Planning cancelled", false);
}

void LabSession::invalidatePlanning() {
  if (!handOff_.invalidate())
    return;
  changes_ |= kPlanningChanged;
  if (statusDescribesPlanning_)
    setStatus(std::string(), false);
}

}  // namespace redlab
