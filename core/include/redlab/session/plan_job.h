#pragma once
/// \file
/// A planned run of Sec. 2.3 as a value that leaves the session and comes back: the session
/// copies what the run needs into a PlanJob (LabSession::preparePlan()), runPlanJob() does the
/// work without the session, on any thread, and LabSession::acceptPlan() installs the
/// PlanOutcome if nothing has changed since. A front end can so plan a long run (N up to 10^7)
/// on a worker thread while the window goes on.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/motion/comparison.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"

namespace redlab {

/// Everything one run needs, copied from the session: nothing in it refers back to the session,
/// so a worker thread may read it while the session goes on changing. The tasks and the cost
/// are shared with the session's problem; they are immutable after construction.
struct PlanJob {
  /// The scene's problem (method, parameters, tasks, cost).
  RedundancyProblem problem{};
  /// The scene's T, N, alpha and integrator, from the start posture to the planned target.
  TrajectoryPlan plan{};
  std::vector<Obstacle> obstacles{};
  /// Compare mode: the scene's own variant first, then one per ghost in the session's order.
  /// Empty when compare mode is off.
  std::vector<ComparisonVariant> variants{};
  CollisionCheckOptions collisionOptions{};
  /// The cursor stays where it was (a re-run after an edit) rather than going back to 0.
  bool keepCursor{false};
  /// The session's plan generation when the job was made; a different one at acceptPlan()
  /// means the scene changed meanwhile and the outcome describes another scene.
  std::uint64_t generation{0};

  /// Steps the job records over all its runs: (N + 1) per arm. What a progress bar counts to.
  long long totalSteps() const;
};

/// What runPlanJob() produced, to hand to LabSession::acceptPlan().
struct PlanOutcome {
  std::uint64_t generation{0};
  bool keepCursor{false};
  TrajectoryPlan plan{};
  /// The scene's run (empty when it failed at the first step, threw, or was cancelled).
  TrajectoryResult run{};
  /// The scene's run's figures, summed while it ran (RunReporter).
  RunReport report{};
  /// Compare mode: one row and one run per variant of the job, the scene's first.
  std::vector<ComparisonFigures> rows{};
  std::vector<TrajectoryResult> variantRuns{};
  /// Why there is no run at all (an exception from the plan's checks or the method), or empty.
  std::string error{};
  /// The cancel flag stopped the job; nothing of it is to be installed.
  bool cancelled{false};
};

/// Runs the job: runTrajectory() of the scene's problem with a RunReporter on its steps, or
/// compareVariants() of all the variants in compare mode. Touches nothing but the job, `cancel` and
/// `stepsDone`, so it is safe on another thread while the session changes. It stops early
/// (outcome.cancelled) once `cancel` reads true, and adds one to `stepsDone` per recorded step of
/// every run. Never throws: a failure lands in outcome.error.
PlanOutcome runPlanJob(const PlanJob& job, const std::atomic<bool>* cancel = nullptr,
                       std::atomic<long long>* stepsDone = nullptr);

/// The lab session's hand-over of plans to a runner (a worker thread), a part of LabSession:
/// which jobs go out, the job awaited, and the generation that tells a stale outcome.
class PlanHandOff {
 public:
  /// Jobs of at least `fromSteps` steps go to `runner`; an empty runner keeps every plan.
  void setRunner(std::function<void(PlanJob)> runner, long long fromSteps);
  /// True when `job` is to be handed out rather than run in the call.
  bool takes(const PlanJob& job) const { return runner_ && job.totalSteps() >= fromSteps_; }
  /// Hands `job` out and awaits it.
  void handOut(PlanJob job);
  /// The generation a job prepared now is tagged with.
  std::uint64_t generation() const { return generation_; }
  /// Makes every outcome in flight stale; returns whether a job was awaited (it no longer is).
  bool invalidate();
  /// An outcome of the current generation came back: returns whether it was awaited.
  bool arrived() { return std::exchange(awaiting_, false); }
  /// True while a handed-out job of the current generation is awaited.
  bool awaiting() const { return awaiting_; }
  /// Steps of the awaited job (0 when none).
  long long steps() const { return awaiting_ ? steps_ : 0; }

 private:
  std::function<void(PlanJob)> runner_{};
  long long fromSteps_{0};
  /// Bumped by every change that makes a planned outcome describe another scene.
  std::uint64_t generation_{0};
  bool awaiting_{false};
  long long steps_{0};
};

}  // namespace redlab
