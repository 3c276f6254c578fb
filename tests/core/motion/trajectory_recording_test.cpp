// How a run hands out its steps: kept whole in one block,
// streamed one instant at a time with nothing kept, refused before it starts when keeping it
// would exceed the memory budget, cancelled by its observer, and refused for a deceleration
// that makes Eq. 2.69 diverge.
#include <gtest/gtest.h>

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"
#include "redlab/motion/trajectory_csv.h"
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::shipped;

std::string refusal(const RedundancyProblem& problem, const TrajectoryPlan& plan,
                    const Environment& environment = {}, TrajectoryRecording recording = {}) {
  try {
    runTrajectory(problem, plan, environment, recording);
  } catch (const std::invalid_argument& error) {
    return error.what();
  }
  return {};
}

TEST(TrajectoryRecording, AStreamedRunHandsOutTheStepsOfTheKeptRunAndKeepsOnlyTheLast) {
  // Example 2.9 (obstacle avoidance, active rows in some steps): the streamed run must be the
  // same run, instant for instant, not an approximation of it.
  const Scenario s = shipped("example-2.9");
  const TrajectoryResult kept = runTrajectory(s);
  ASSERT_FALSE(kept.failed) << kept.message;

  std::vector<Eigen::VectorXd> postures;
  std::vector<std::uint32_t> bits;
  std::vector<int> indices;
  TrajectoryRecording streaming;
  streaming.keepEveryStep = false;
  streaming.onStep = [&](const TrajectoryHistory& history, int column, int index) {
    EXPECT_EQ(column, 0);
    EXPECT_EQ(history.steps(), 1);
    postures.push_back(history.q().col(column));
    bits.push_back(history.activeTaskBits(column));
    indices.push_back(index);
    return true;
  };
  const TrajectoryResult streamed = runTrajectory(s.problem, s.plan, s.obstacles, streaming);

  EXPECT_EQ(streamed.size(), 1);
  EXPECT_EQ(streamed.recordedSteps, kept.recordedSteps);
  EXPECT_EQ(kept.recordedSteps, s.plan.intervals + 1);
  ASSERT_EQ(static_cast<int>(postures.size()), kept.size());
  int active = 0;
  for (int k = 0; k < kept.size(); ++k) {
    EXPECT_EQ(indices[static_cast<std::size_t>(k)], k);
    EXPECT_EQ(postures[static_cast<std::size_t>(k)], kept.history.q().col(k)) << "step " << k;
    EXPECT_EQ(bits[static_cast<std::size_t>(k)], kept.history.activeTaskBits(k));
    active += bits[static_cast<std::size_t>(k)] != 0 ? 1 : 0;
  }
  EXPECT_GT(active, 0) << "the avoidance task acts in Example 2.9";
  EXPECT_EQ(streamed.finalPosture(), kept.finalPosture());
  EXPECT_EQ(streamed.finalTaskPosition(), kept.finalTaskPosition());
  EXPECT_EQ(streamed.residual, kept.residual);
  EXPECT_EQ(streamed.reachedTarget, kept.reachedTarget);
}

TEST(TrajectoryRecording, TheCsvWrittenWhileStreamingEqualsTheCsvOfTheKeptRun) {
  const Scenario s = shipped("example-2.7");
  std::ostringstream fromHistory;
  writeTrajectoryCsv(s.problem.model, s.problem.space, runTrajectory(s), fromHistory);

  std::ostringstream streamedCsv;
  TrajectoryCsvWriter writer(s.problem.model, s.problem.space, streamedCsv);
  TrajectoryRecording streaming;
  streaming.keepEveryStep = false;
  streaming.onStep = [&](const TrajectoryHistory& history, int column, int) {
    writer.writeRow(history, column);
    return true;
  };
  runTrajectory(s.problem, s.plan, s.obstacles, streaming);
  EXPECT_EQ(streamedCsv.str(), fromHistory.str());
  // One header and N + 1 rows; the q2 task of Example 2.7 is named where it acts.
  const std::string csv = fromHistory.str();
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), s.plan.intervals + 2);
  EXPECT_NE(csv.find(",q2"), std::string::npos) << csv.substr(0, 400);
}

TEST(TrajectoryRecording, TheCollisionMonitorFedStepByStepAgreesWithTheCheckOfTheHistory) {
  const Scenario s = shipped("example-2.9");
  const TrajectoryResult kept = runTrajectory(s);
  const CollisionCheckOptions soi = CollisionCheckOptions::linkLineVersusSoi();
  RunCollisionMonitor monitor(s.problem.model, s.obstacles, soi);
  TrajectoryRecording streaming;
  streaming.keepEveryStep = false;
  streaming.onStep = [&](const TrajectoryHistory& history, int column, int index) {
    monitor.add(index, history.time(column), history.q().col(column));
    return true;
  };
  runTrajectory(s.problem, s.plan, s.obstacles, streaming);
  const RunCollisionSummary whole = checkTrajectory(s.problem.model, kept, s.obstacles, soi);
  const RunCollisionSummary& streamed = monitor.summary();
  EXPECT_GT(whole.collidingSteps, 600) << "Example 2.9's link settles inside the SOI";
  EXPECT_EQ(streamed.collidingSteps, whole.collidingSteps);
  EXPECT_EQ(streamed.firstCollidingStep, whole.firstCollidingStep);
  EXPECT_EQ(streamed.lastCollidingStep, whole.lastCollidingStep);
  EXPECT_EQ(streamed.touchCount, whole.touchCount);
  EXPECT_EQ(streamed.minClearance, whole.minClearance);
  EXPECT_EQ(streamed.minClearanceStep, whole.minClearanceStep);
  EXPECT_DOUBLE_EQ(streamed.minClearanceTime, kept.history.time(whole.minClearanceStep));
}

TEST(TrajectoryRecording, TheHistoryGrowsWithNTimesNAndNotWithTheObstacles) {
  // The old history kept diag(W_c) for every link-obstacle pair at every step: a 32-joint arm
  // among 64 obstacles reserved 16.6 GB for 10^6 steps. Now a step is 2n + 3m + min(m, n) + 4
  // doubles whatever the obstacles: 608 bytes at n = 32, m = 2.
  EXPECT_EQ(TrajectoryHistory::valuesPerStep(32, 2), 76);
  EXPECT_EQ(TrajectoryHistory::bytesFor(32, 2, 1000001), 608u * 1000001u);
  EXPECT_EQ(TrajectoryHistory::valuesPerStep(3, 2), 18);

  const Scenario s = shipped("example-2.9");  // one obstacle
  TrajectoryPlan plan = s.plan;
  plan.intervals = 50;
  std::vector<Obstacle> many(64, s.obstacles.front());
  const TrajectoryResult withMany = runTrajectory(s.problem, plan, many);
  const TrajectoryResult withOne = runTrajectory(s.problem, plan, s.obstacles);
  EXPECT_EQ(withMany.size(), 51);
  EXPECT_EQ(withMany.history.q().rows(), withOne.history.q().rows());
  EXPECT_EQ(withMany.history.time().cols(), withOne.history.time().cols());
}

TEST(TrajectoryRecording, KeepingARunOverTheBudgetIsRefusedBeforeItStartsNamingNnAndObstacles) {
  const ArmModel snake = samples::randomRevoluteArm(7, 32);
  RedundancyProblem problem;
  problem.model = snake;
  TrajectoryPlan plan;
  plan.initialPosture = Eigen::VectorXd::Constant(32, 0.1);
  plan.target = Eigen::Vector2d(0.5, 0.5);
  plan.intervals = 10000000;
  std::vector<Obstacle> obstacles(64, Obstacle{});
  for (std::size_t i = 0; i < obstacles.size(); ++i) {
    obstacles[i].centre = Eigen::Vector2d(20.0 + static_cast<double>(i), 20.0);
    obstacles[i].radius = 0.1;
  }
  bool started = false;
  TrajectoryRecording recording;
  recording.onStep = [&](const TrajectoryHistory&, int, int) { return started = true; };
  const std::string message = refusal(problem, plan, obstacles, recording);
  EXPECT_FALSE(started) << "refused before the first step";
  EXPECT_NE(message.find("N = 10000000"), std::string::npos) << message;
  EXPECT_NE(message.find("n = 32"), std::string::npos) << message;
  EXPECT_NE(message.find("64 obstacles"), std::string::npos) << message;
  EXPECT_NE(message.find("5.66 GiB"), std::string::npos) << message;  // 608 B x (10^7 + 1)
  EXPECT_NE(message.find("2 GiB"), std::string::npos) << message;
  EXPECT_LT(message.size(), 300u);

  // The same run streamed keeps nothing and is not refused; a short one is not either.
  EXPECT_NO_THROW(checkHistoryBudget(problem, plan, obstacles, 0));
  plan.intervals = 100;
  EXPECT_EQ(refusal(problem, plan, obstacles), "");
}

TEST(TrajectoryRecording, AnObserverThatSaysStopCancelsTheRunAndKeepsWhatWasRecorded) {
  const Scenario s = shipped("example-2.6");
  TrajectoryRecording recording;
  recording.onStep = [](const TrajectoryHistory&, int, int index) { return index < 10; };
  const TrajectoryResult run = runTrajectory(s.problem, s.plan, s.obstacles, recording);
  EXPECT_TRUE(run.cancelled);
  EXPECT_FALSE(run.failed);
  EXPECT_FALSE(run.reachedTarget);
  EXPECT_EQ(run.size(), 11);
  EXPECT_EQ(run.recordedSteps, 11);
  EXPECT_NE(run.message.find("cancelled at step 11"), std::string::npos) << run.message;
  EXPECT_EQ(run.history.q().col(10), runTrajectory(s).history.q().col(10));
}

TEST(TrajectoryRecording, ADecelerationAboveNIsRefusedAndAlphaEqualToNStillArrives) {
  // Along an ideally tracked line Eq. 2.69 multiplies the error by 1 - alpha / j with j
  // intervals left. For alpha <= N no partial product exceeds 1; for alpha > N the first
  // factor is already negative and the product grows like a binomial coefficient: Example 2.6
  // with alpha = 2000 = 2N printed 300-digit postures before.
  const Scenario s = shipped("example-2.6");
  TrajectoryPlan plan = s.plan;
  ASSERT_EQ(plan.intervals, 1000);
  plan.deceleration = 2000.0;
  const std::string message = refusal(s.problem, plan);
  EXPECT_NE(message.find("deceleration alpha"), std::string::npos) << message;
  EXPECT_NE(message.find("at most N = 1000"), std::string::npos) << message;
  plan.deceleration = 1000.5;
  EXPECT_NE(refusal(s.problem, plan), "");

  plan.deceleration = 1000.0;
  const TrajectoryResult run = runTrajectory(s.problem, plan, s.obstacles);
  EXPECT_FALSE(run.failed) << run.message;
  EXPECT_TRUE(run.reachedTarget) << run.message;
  for (int k = 0; k < run.size(); ++k)
    ASSERT_TRUE(run.history.q().col(k).allFinite()) << "step " << k;
}

}  // namespace
}  // namespace redlab
