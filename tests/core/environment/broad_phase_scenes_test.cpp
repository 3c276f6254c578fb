// The broad phase changes no result. Every shipped scene (its own method and each compare
// variant) and the benchmarks' crowded arms run twice: as shipped, where the avoidance task
// and the Box2D check ask the broad phase, and with the brute-force reference, which measures
// every (link, obstacle) pair and fills every row of the task's block as the code did before
// the broad phase. The reference is the oracle; the two must give the same active pairs at
// every step and the same postures.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "crowded_arms.h"
#include "redlab/environment/broad_phase.h"
#include "redlab/environment/collision_check.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

// The oracle: the avoidance task evaluated without a broad phase, every pair measured, and its
// block handed on as a plain dense block (no listed rows), so the stacking and the solvers read
// all of its rows.
class BruteForceObstacleTask final : public AdditionalTask {
 public:
  explicit BruteForceObstacleTask(const ObstacleAvoidanceTask& task)
      : task_(task.weight(), task.rule(), task.recoveryGain()) {}
  std::string name() const override { return task_.name(); }
  int rowCount(const ArmModel& model, const Environment& environment) const override {
    return task_.rowCount(model, environment);
  }
  void evaluate(const ArmModel& model, const Eigen::VectorXd& q, const Environment& environment,
                TaskBlock& block) const override {
    task_.evaluate(model, q, Environment(environment.obstacles()), block);
    block.listsRows = false;
    block.listedRows.clear();
  }

 private:
  ObstacleAvoidanceTask task_;
};

RedundancyProblem withBruteForce(const RedundancyProblem& problem) {
  RedundancyProblem reference = problem;
  for (auto& task : reference.tasks)
    if (const auto avoidance = std::dynamic_pointer_cast<const ObstacleAvoidanceTask>(task))
      task = std::make_shared<BruteForceObstacleTask>(*avoidance);
  return reference;
}

std::vector<int> activeRows(const TaskBlock& block) {
  std::vector<int> rows;
  for (int i = 0; i < block.rows(); ++i)
    if (block.weights[i] > 0.0)
      rows.push_back(i);
  return rows;
}

// The Box2D check of a run, brute force: every pair of every instant measured from scratch.
struct BruteCollisions {
  int collidingSteps{0};
  std::vector<std::vector<int>> touches;  // step, link, obstacle
  double minClearance{std::numeric_limits<double>::infinity()};
};

BruteCollisions bruteCheck(const ArmModel& model, const TrajectoryResult& run,
                           const std::vector<Obstacle>& obstacles) {
  BruteCollisions result;
  std::vector<Obstacle> placed = obstacles;
  std::vector<bool> was(obstacles.size() * static_cast<std::size_t>(model.dof()), false);
  for (int k = 0; k < run.size(); ++k) {
    for (std::size_t o = 0; o < obstacles.size(); ++o)
      placed[o].centre = obstacles[o].centre + obstacles[o].velocity * run.history.time(k);
    const CollisionReport report =
        checkCollisions(model, Eigen::VectorXd(run.history.q().col(k)), placed);
    result.collidingSteps += report.anyOverlap;
    for (std::size_t p = 0; p < report.pairs.size(); ++p) {
      const LinkObstacleContact& c = report.pairs[p];
      if (c.overlapping && !was[p])
        result.touches.push_back({k, c.link, c.obstacle});
      was[p] = c.overlapping;
    }
    result.minClearance = std::min(result.minClearance, report.minClearance);
  }
  return result;
}

// Runs `problem` as shipped and with the oracle, and compares what the broad phase may not
// change.
void expectSameRun(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                   const std::vector<Obstacle>& obstacles) {
  const TrajectoryResult run = runTrajectory(problem, plan, obstacles);
  const TrajectoryResult reference = runTrajectory(withBruteForce(problem), plan, obstacles);
  ASSERT_EQ(run.failed, reference.failed) << run.message << " / " << reference.message;
  ASSERT_EQ(run.size(), reference.size());
  EXPECT_EQ(run.reachedTarget, reference.reachedTarget);
  for (int k = 0; k < run.size(); ++k) {
    SCOPED_TRACE("step " + std::to_string(k));
    ASSERT_LE((run.history.q().col(k) - reference.history.q().col(k)).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_EQ(run.history.activeTaskBits(k), reference.history.activeTaskBits(k));
  }

  // The active (obstacle, link) pairs, row for row, at every posture of the run, with a
  // broad phase kept warm from step to step as a run keeps it.
  ObstacleBroadPhase broadPhase;
  const Environment indexed(obstacles, &broadPhase);
  for (const auto& task : problem.tasks) {
    const auto avoidance = std::dynamic_pointer_cast<const ObstacleAvoidanceTask>(task);
    if (!avoidance)
      continue;
    const BruteForceObstacleTask oracle(*avoidance);
    TaskBlock block;
    TaskBlock expected;
    for (int k = 0; k < run.size(); ++k) {
      SCOPED_TRACE("posture " + std::to_string(k));
      const Eigen::VectorXd q = run.history.q().col(k);
      avoidance->evaluate(problem.model, q, indexed, block);
      oracle.evaluate(problem.model, q, obstacles, expected);
      ASSERT_EQ(activeRows(block), activeRows(expected));
      ASSERT_EQ(block.jacobian, expected.jacobian);
      ASSERT_EQ(block.desiredRate, expected.desiredRate);
      ASSERT_EQ(block.weights, expected.weights);
    }
  }

  const RunCollisionSummary collisions = checkTrajectory(problem.model, run, obstacles);
  const BruteCollisions brute = bruteCheck(problem.model, run, obstacles);
  EXPECT_EQ(collisions.collidingSteps, brute.collidingSteps);
  ASSERT_EQ(collisions.touchCount, static_cast<int>(brute.touches.size()));
  for (std::size_t t = 0; t < collisions.touches.size(); ++t)
    EXPECT_EQ((std::vector<int>{collisions.touches[t].step, collisions.touches[t].link,
                                collisions.touches[t].obstacle}),
              brute.touches[t]);
  // Box2D computes in floats and warm-starts a run's queries, so the two agree to its
  // resolution only.
  if (std::isfinite(brute.minClearance))
    EXPECT_NEAR(collisions.minClearance, brute.minClearance, 1e-6);
  else
    EXPECT_FALSE(std::isfinite(collisions.minClearance));
}

TEST(BroadPhaseScenes, EveryShippedSceneRunsAsTheBruteForceReference) {
  int withObstacles = 0;
  for (const std::string& name : samples::kShippedScenarios) {
    SCOPED_TRACE(name);
    const Scenario scenario = samples::shipped(name);
    withObstacles += !scenario.obstacles.empty();
    expectSameRun(scenario.problem, scenario.plan, scenario.obstacles);
    for (const ScenarioVariant& variant : scenario.variants) {
      SCOPED_TRACE(variant.label);
      expectSameRun(variantProblem(scenario, variant), scenario.plan, scenario.obstacles);
    }
  }
  EXPECT_GE(withObstacles, 4);  // the comparison met obstacles, not only empty rooms
}

TEST(BroadPhaseScenes, TheBenchmarksArmsRunAsTheBruteForceReference) {
  for (const auto& arm : {samples::guardedArm(3, 10), samples::guardedArm(20, 20),
                          samples::guardedArm(50, 10), samples::armInRoom(true)}) {
    SCOPED_TRACE(arm.problem.model.name + " among " + std::to_string(arm.obstacles.size()));
    expectSameRun(arm.problem, arm.plan, arm.obstacles);
  }
}

}  // namespace
}  // namespace redlab
