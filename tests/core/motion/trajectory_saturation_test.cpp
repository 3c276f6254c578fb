// sns's task scale and saturated joints in a run's history: recorded per step for
// sns only, consistent with the rates the run took, and tallied alike kept or streamed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstddef>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "redlab/methods/solvers/saturation_in_null_space.h"
#include "redlab/motion/trajectory.h"
#include "redlab/motion/trajectory_csv.h"
#include "redlab/scenario/scenario.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::shipped;

// The shipped scene in which sns meets its bound |q-dot_i| <= 0.4.
constexpr const char* kSnsScene = "compare-sns-dls";

// The lines of a CSV text, each split at its commas (an empty last field kept).
std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> fields(1);
    for (char c : line) {
      if (c == ',')
        fields.emplace_back();
      else
        fields.back() += c;
    }
    rows.push_back(std::move(fields));
  }
  return rows;
}

// The 1-based numbers of the joints in `bits`, joined by '+', written here independently of
// the CSV writer.
std::string jointNumbers(std::uint32_t bits) {
  std::string text;
  for (int j = 0; j < 32; ++j)
    if ((bits >> j) & 1u)
      text += (text.empty() ? "" : "+") + std::to_string(j + 1);
  return text;
}

TEST(TrajectorySaturation, OnlySnsHistoriesCarryTheTwoExtraRows) {
  for (int n : {3, 20, 32})
    for (int m : {2, 3})
      EXPECT_EQ(TrajectoryHistory::valuesPerStep(n, m, true),
                TrajectoryHistory::valuesPerStep(n, m) + 2);
  Scenario scene = shipped(kSnsScene);
  ASSERT_EQ(scene.problem.settings.method, Method::SaturationInNullSpace);
  EXPECT_TRUE(recordsSaturation(scene.problem));
  scene.problem.settings.method = Method::DampedLeastSquares;
  EXPECT_FALSE(recordsSaturation(scene.problem));
  const TrajectoryResult dls = runTrajectory(scene.problem, scene.plan, scene.obstacles);
  ASSERT_FALSE(dls.failed) << dls.message;
  EXPECT_FALSE(dls.history.recordsSaturation());
  for (int k = 0; k < dls.size(); ++k) {
    EXPECT_EQ(dls.history.taskScale(k), 1.0);
    EXPECT_EQ(dls.history.saturatedJointBits(k), 0u);
  }
  const SaturationTally none = tallySaturation(dls.history);
  EXPECT_EQ(none.minTaskScale, 1.0);
  EXPECT_EQ(none.scaledSteps, 0);
  EXPECT_TRUE(none.saturatedSteps.empty());
}

TEST(TrajectorySaturation, TheRecordedScaleAndJointsAreThoseOfTheRatesTaken) {
  const Scenario scene = shipped(kSnsScene);
  const TrajectoryResult run = runTrajectory(scene);
  ASSERT_FALSE(run.failed) << run.message;
  const ArmModel& model = scene.problem.model;
  const Eigen::VectorXd& bounds = scene.problem.settings.rateBounds;
  const double dt = scene.plan.period / scene.plan.intervals;
  int slowed = 0;
  int saturatedAtSomeStep = 0;
  Eigen::VectorXd lower, upper;
  for (int k = 0; k + 1 < run.size(); ++k) {
    SCOPED_TRACE("step " + std::to_string(k + 1));
    const TrajectorySample sample = run.sample(k);
    ASSERT_GE(sample.taskScale, 0.0);
    ASSERT_LE(sample.taskScale, 1.0);
    // J q-dot = s x-dot: the scale recorded is the one the rates of the step achieved.
    EXPECT_LE((sample.achievedVelocity - sample.taskScale * sample.plannedVelocity).norm(),
              1e-9 * (1.0 + sample.plannedVelocity.norm()));
    // A saturated joint runs at a bound of its box; every rate stays inside the box.
    computeRateBox(model, sample.q, bounds, dt, lower, upper);
    for (int j = 0; j < model.dof(); ++j) {
      EXPECT_GE(sample.jointRates[j], lower[j] - 1e-12);
      EXPECT_LE(sample.jointRates[j], upper[j] + 1e-12);
    }
    for (int j : sample.saturatedJoints) {
      const double rate = sample.jointRates[j];
      EXPECT_TRUE(rate == lower[j] || rate == upper[j]) << "joint " << j + 1 << " at " << rate;
    }
    slowed += sample.taskScale < 1.0 ? 1 : 0;
    saturatedAtSomeStep += sample.saturatedJoints.empty() ? 0 : 1;
  }
  EXPECT_GT(slowed, 0) << "the scene is meant to slow the task";
  EXPECT_GT(saturatedAtSomeStep, 0);
  // Nothing is resolved at the last instant: scale 1, no joint held.
  EXPECT_EQ(run.last().taskScale, 1.0);
  EXPECT_TRUE(run.last().saturatedJoints.empty());
}

TEST(TrajectorySaturation, AStreamedRunTalliesAsTheKeptOne) {
  const Scenario scene = shipped(kSnsScene);
  const TrajectoryResult kept = runTrajectory(scene);
  const SaturationTally whole = tallySaturation(kept.history);

  SaturationTally streamed;
  TrajectoryRecording recording;
  recording.keepEveryStep = false;
  recording.onStep = [&](const TrajectoryHistory& history, int column, int) {
    EXPECT_TRUE(history.recordsSaturation());
    streamed.add(history, column);
    return true;
  };
  const TrajectoryResult last =
      runTrajectory(scene.problem, scene.plan, scene.obstacles, recording);
  EXPECT_EQ(last.recordedSteps, kept.recordedSteps);
  EXPECT_EQ(streamed.minTaskScale, whole.minTaskScale);
  EXPECT_EQ(streamed.scaledSteps, whole.scaledSteps);
  EXPECT_EQ(streamed.saturatedSteps, whole.saturatedSteps);

  // The tally agrees with the samples, counted here from them.
  double smallest = 1.0;
  int scaled = 0;
  std::vector<int> perJoint(static_cast<std::size_t>(scene.problem.model.dof()), 0);
  for (int k = 0; k < kept.size(); ++k) {
    const TrajectorySample sample = kept.sample(k);
    smallest = std::min(smallest, sample.taskScale);
    scaled += sample.taskScale < 1.0 ? 1 : 0;
    for (int j : sample.saturatedJoints)
      ++perJoint[static_cast<std::size_t>(j)];
  }
  EXPECT_EQ(whole.minTaskScale, smallest);
  EXPECT_LT(whole.minTaskScale, 1.0);
  EXPECT_EQ(whole.scaledSteps, scaled);
  EXPECT_EQ(whole.saturatedSteps, perJoint);
}

TEST(TrajectorySaturation, TheMemoryBudgetCountsTheExtraRows) {
  const Scenario scene = shipped(kSnsScene);
  const int n = scene.problem.model.dof();
  const int m = taskDimension(scene.problem.space);
  const long long steps = scene.plan.intervals + 1LL;
  const std::size_t snsBytes = TrajectoryHistory::bytesFor(n, m, steps, true);
  // A budget between the plain and the sns history refuses the sns run only.
  const std::size_t budget = TrajectoryHistory::bytesFor(n, m, steps) + sizeof(double);
  ASSERT_LT(budget, snsBytes);
  EXPECT_THROW(checkHistoryBudget(scene.problem, scene.plan, scene.obstacles, budget),
               std::invalid_argument);
  RedundancyProblem dls = scene.problem;
  dls.settings.method = Method::DampedLeastSquares;
  EXPECT_NO_THROW(checkHistoryBudget(dls, scene.plan, scene.obstacles, budget));
}

TEST(TrajectorySaturation, TheCsvOfAnSnsRunCarriesEachStepsScaleAndSaturatedJoints) {
  const Scenario scene = shipped(kSnsScene);
  const TrajectoryResult run = runTrajectory(scene);
  ASSERT_FALSE(run.failed) << run.message;
  std::ostringstream text;
  writeTrajectoryCsv(scene.problem.model, scene.problem.space, run, text);
  const std::vector<std::vector<std::string>> rows = csvRows(text.str());
  ASSERT_EQ(rows.size(), static_cast<std::size_t>(run.size()) + 1);
  const std::vector<std::string>& header = rows.front();
  ASSERT_GE(header.size(), 3u);
  // The two columns follow the common ones, which keep their order.
  const std::vector<std::string> common =
      trajectoryCsvHeader(scene.problem.model, scene.problem.space);
  EXPECT_TRUE(std::equal(common.begin(), common.end(), header.begin()));
  EXPECT_EQ(header.size(), common.size() + 2);
  EXPECT_EQ(header[header.size() - 2], "task_scale");
  EXPECT_EQ(header.back(), "saturated_joints");

  const SaturationTally tally = tallySaturation(run.history);
  ASSERT_LT(tally.minTaskScale, 1.0) << "the scene is meant to slow the task";
  double smallest = 1.0;
  int withSaturation = 0;
  for (int k = 0; k < run.size(); ++k) {
    SCOPED_TRACE("row " + std::to_string(k + 1));
    const std::vector<std::string>& row = rows[static_cast<std::size_t>(k) + 1];
    ASSERT_EQ(row.size(), header.size());
    const double scale = std::stod(row[header.size() - 2]);
    // Twelve significant digits, as every number of the CSV.
    EXPECT_NEAR(scale, run.history.taskScale(k), 1e-11);
    smallest = std::min(smallest, scale);
    EXPECT_EQ(row.back(), jointNumbers(run.history.saturatedJointBits(k)));
    withSaturation += row.back().empty() ? 0 : 1;
  }
  EXPECT_NEAR(smallest, tally.minTaskScale, 1e-11);
  EXPECT_GT(withSaturation, 0);
  // The last instant resolves nothing: the task met, no joint held.
  EXPECT_EQ(rows.back()[header.size() - 2], "1");
  EXPECT_EQ(rows.back().back(), "");
}

TEST(TrajectorySaturation, TheCsvOfAnotherMethodKeepsItsColumns) {
  Scenario scene = shipped(kSnsScene);
  scene.problem.settings.method = Method::DampedLeastSquares;
  const TrajectoryResult run = runTrajectory(scene);
  ASSERT_FALSE(run.failed) << run.message;
  std::ostringstream text;
  writeTrajectoryCsv(scene.problem.model, scene.problem.space, run, text);
  const std::vector<std::vector<std::string>> rows = csvRows(text.str());
  ASSERT_FALSE(rows.empty());
  // Today's columns of the PRR arm, as CSV consumers read them before sns had its own.
  const std::vector<std::string> expected{"t_s",
                                          "q1_m",
                                          "q2_rad",
                                          "q3_rad",
                                          "qdot1_m_s",
                                          "qdot2_rad_s",
                                          "qdot3_rad_s",
                                          "x_m",
                                          "y_m",
                                          "xdot_m_s",
                                          "ydot_m_s",
                                          "planned_xdot_m_s",
                                          "planned_ydot_m_s",
                                          "path_deviation_m",
                                          "active_tasks"};
  EXPECT_EQ(rows.front(), expected);
  for (const std::vector<std::string>& row : rows)
    EXPECT_EQ(row.size(), expected.size());
}

}  // namespace
}  // namespace redlab
