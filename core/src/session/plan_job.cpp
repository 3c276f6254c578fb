#include "redlab/session/plan_job.h"

#include <exception>
#include <stdexcept>
#include <utility>
#include <vector>

namespace redlab {

long long PlanJob::totalSteps() const {
  const long long arms = variants.empty() ? 1 : static_cast<long long>(variants.size());
  return arms * (static_cast<long long>(plan.intervals) + 1);
}

PlanOutcome runPlanJob(const PlanJob& job, const std::atomic<bool>* cancel,
                       std::atomic<long long>* stepsDone) {
  PlanOutcome outcome;
  outcome.generation = job.generation;
  outcome.keepCursor = job.keepCursor;
  outcome.plan = job.plan;
  TrajectoryRecording recording;
  if (cancel || stepsDone) {
    // Relaxed is enough on both sides: the counter is only read for a progress bar, and the
    // flag only has to be seen eventually; the outcome itself travels by the caller's own
    // hand-over (a queued call, a join), which orders everything else.
    recording.onStep = [cancel, stepsDone](const TrajectoryHistory&, int, int) {
      if (stepsDone)
        stepsDone->fetch_add(1, std::memory_order_relaxed);
      return !(cancel && cancel->load(std::memory_order_relaxed));
    };
  }
  try {
    if (job.variants.empty()) {
      RunReporter reporter(job.problem, job.plan, job.obstacles, job.collisionOptions);
      TrajectoryRecording reporting = recording;
      reporting.onStep = [&](const TrajectoryHistory& history, int column, int index) {
        reporter.add(history, column, index);
        return !recording.onStep || recording.onStep(history, column, index);
      };
      outcome.run = runTrajectory(job.problem, job.plan, job.obstacles, reporting);
      outcome.report = reporter.finish(outcome.run);
      outcome.cancelled = outcome.run.cancelled;
    } else {
      std::vector<RunReport> reports;
      outcome.rows = compareVariants(job.variants, job.plan, job.obstacles, job.collisionOptions,
                                     &outcome.variantRuns, recording, &reports);
      outcome.cancelled = !outcome.variantRuns.empty() && outcome.variantRuns.back().cancelled;
      if (!outcome.cancelled) {
        // The scene's row is a run like the others; with no run, its row says why.
        if (outcome.variantRuns.front().size() == 0)
          throw std::invalid_argument(outcome.rows.front().message);
        outcome.run = std::move(outcome.variantRuns.front());
        outcome.report = std::move(reports.front());
      }
    }
  } catch (const std::exception& error) {
    // Also std::bad_alloc: a history the budget allows may still not fit in this machine.
    outcome.error = error.what();
  }
  if (outcome.cancelled) {
    // Nothing of a cancelled job is installed; what it recorded would only take memory.
    outcome.run = TrajectoryResult{};
    outcome.rows.clear();
    outcome.variantRuns.clear();
  }
  return outcome;
}

void PlanHandOff::setRunner(std::function<void(PlanJob)> runner, long long fromSteps) {
  runner_ = std::move(runner);
  fromSteps_ = fromSteps;
}

void PlanHandOff::handOut(PlanJob job) {
  awaiting_ = true;
  steps_ = job.totalSteps();
  runner_(std::move(job));
}

bool PlanHandOff::invalidate() {
  ++generation_;
  return std::exchange(awaiting_, false);
}

}  // namespace redlab
