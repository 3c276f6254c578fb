// Compare mode's figures: one row per variant, each matching the variant's own run, and the
// classic contrasts of the chapter visible in the numbers.
#include <gtest/gtest.h>

#include "redlab/motion/comparison.h"
#include "redlab/scenario/scenario.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::shipped;

TEST(Comparison, OneRowPerVariantMatchingItsOwnRun) {
  // Examples 2.7 and 2.8 on the plan of Example 2.7: the two joint-limit methods of Sec. 2.4.1.
  const Scenario inequality = shipped("example-2.7");
  const Scenario optimization = shipped("example-2.8");
  const std::vector<ComparisonVariant> variants = {{"inequality", inequality.problem},
                                                   {"optimization", optimization.problem}};
  std::vector<TrajectoryResult> runs;
  const std::vector<ComparisonFigures> rows =
      compareVariants(variants, inequality.plan, {}, {}, &runs);
  ASSERT_EQ(rows.size(), 2u);
  ASSERT_EQ(runs.size(), 2u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].label);
    const TrajectoryResult alone =
        runTrajectory(variants[i].problem, inequality.plan, inequality.obstacles);
    EXPECT_EQ(rows[i].label, variants[i].label);
    EXPECT_EQ(runs[i].finalPosture(), alone.finalPosture());
    EXPECT_DOUBLE_EQ(rows[i].finalError, alone.residual);
    EXPECT_DOUBLE_EQ(rows[i].largestDeviation, alone.history.pathDeviation().maxCoeff());
    EXPECT_DOUBLE_EQ(rows[i].largestJointRate, alone.history.jointRates().cwiseAbs().maxCoeff());
    EXPECT_GT(rows[i].solveMillis, 0.0);
    EXPECT_EQ(rows[i].collidingSteps, 0);
    EXPECT_TRUE(std::isinf(rows[i].smallestClearance)) << "no obstacles";
  }
  // Example 2.7 keeps q2 below its limit 0.1 rad: no violation.
  EXPECT_EQ(rows[0].limitViolations, 0);
}

TEST(Comparison, PseudoInverseSpikesWhereDampedLeastSquaresStaysBounded) {
  // A target 2 cm beyond the PRR arm's reach (y = 1 m): the run drives the arm into the
  // stretched, singular posture, where the pseudo-inverse's rates grow without bound.
  RedundancyProblem pinv;
  pinv.model = prrArm();
  pinv.settings.method = Method::PseudoInverse;
  RedundancyProblem dls = pinv;
  dls.settings.method = Method::DampedLeastSquares;
  dls.settings.lambda = 0.1;
  TrajectoryPlan plan;
  plan.initialPosture = Eigen::Vector3d(0.0, 0.8, 0.6);
  plan.target = Eigen::Vector2d(0.6, 1.02);
  plan.deceleration = 3.0;
  const std::vector<ComparisonFigures> rows =
      compareVariants({{"pinv", pinv}, {"dls", dls}}, plan, {});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_GT(rows[0].largestJointRate, 2.0 * rows[1].largestJointRate)
      << rows[0].largestJointRate << " vs " << rows[1].largestJointRate;
}

TEST(Comparison, ObstacleAvoidanceClearsWhereThePlainMethodCollides) {
  const Scenario avoid = shipped("example-2.9");
  RedundancyProblem plain = avoid.problem;
  plain.tasks.clear();
  plain.settings.method = Method::DampedLeastSquares;
  // The default options are the app's and the CLI's: links against the obstacles' bodies
  // (r_b = r_o - t here, as the file gives no body_radius).
  const std::vector<ComparisonFigures> rows = compareVariants(
      {{"avoidance", avoid.problem}, {"plain dls", plain}}, avoid.plan, avoid.obstacles);
  EXPECT_EQ(rows[0].collidingSteps, 0);
  EXPECT_GT(rows[0].smallestClearance, 0.009);
  EXPECT_GT(rows[1].collidingSteps, 0);
}

// The shipped compare files: the scenario's own method first, then its variants.
std::vector<ComparisonFigures> compareShipped(const std::string& name) {
  const Scenario scenario = shipped(name);
  std::vector<ComparisonVariant> variants = {{"scenario", scenario.problem}};
  for (const ScenarioVariant& variant : scenario.variants)
    variants.push_back({variant.label, variantProblem(scenario, variant)});
  return compareVariants(variants, scenario.plan, scenario.obstacles);
}

TEST(Comparison, ShippedComparisonsShowTheirContrast) {
  const std::vector<ComparisonFigures> singular = compareShipped("compare-pinv-dls");
  ASSERT_EQ(singular.size(), 3u);
  EXPECT_GT(singular[0].largestJointRate, 2.0 * singular[1].largestJointRate);
  EXPECT_GT(singular[1].largestJointRate, singular[2].largestJointRate) << "more damping";

  const std::vector<ComparisonFigures> limits = compareShipped("compare-joint-limits");
  ASSERT_EQ(limits.size(), 2u);
  EXPECT_EQ(limits[0].limitViolations, 0);
  EXPECT_TRUE(limits[0].reachedTarget);

  const std::vector<ComparisonFigures> obstacles = compareShipped("compare-obstacle-avoidance");
  ASSERT_EQ(obstacles.size(), 3u);
  EXPECT_EQ(obstacles[0].collidingSteps, 0);
  EXPECT_GT(obstacles[1].collidingSteps, 0);
  EXPECT_GT(obstacles[2].collidingSteps, 0);
  EXPECT_GT(obstacles[0].largestDeviation, obstacles[1].largestDeviation) << "the detour";
}

TEST(Comparison, ACyclicPathsRowsCarryTheDriftAfterTheLastCycle) {
  const Scenario s = shipped("cyclic-repeatability");
  std::vector<ComparisonVariant> variants = {{"scene", s.problem}};
  for (const ScenarioVariant& variant : s.variants)
    variants.push_back({variant.label, variantProblem(s, variant)});
  std::vector<TrajectoryResult> runs;
  std::vector<RunReport> reports;
  const std::vector<ComparisonFigures> rows =
      compareVariants(variants, s.plan, s.obstacles, {}, &runs, {}, &reports);
  ASSERT_EQ(reports.size(), rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].label);
    ASSERT_TRUE(rows[i].cycleDrift.has_value());
    ASSERT_EQ(static_cast<int>(reports[i].cycleDrift.size()), s.plan.path.cycles);
    EXPECT_EQ(*rows[i].cycleDrift, reports[i].cycleDrift.back());
    EXPECT_EQ(*rows[i].cycleDrift, jointDrift(runs[i].finalPosture(), s.plan.initialPosture));
  }
  // A line has no cycles.
  const Scenario line = shipped("example-2.6");
  EXPECT_FALSE(compareVariants({{"line", line.problem}}, line.plan, {}).front().cycleDrift);
}

TEST(Comparison, CountsSamplesOutsideTheLimits) {
  ArmModel model = prrArm();
  model.joints[1].limits = JointLimits{-0.5, 0.5, 0.1};
  EXPECT_EQ(jointsOutsideLimits(model, Eigen::Vector3d(0.0, 0.4, 3.0)), 0);
  EXPECT_EQ(jointsOutsideLimits(model, Eigen::Vector3d(0.0, 0.6, 3.0)), 1);
}

}  // namespace
}  // namespace redlab
