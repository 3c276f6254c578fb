// Where tracking a path stops being stable (path_gain_stability.h): the bounds of Euler and
// RK4 against their stability functions, the one refusal every front end words, and the run
// that stops as diverged, with the cause, when it is given such a plan in code.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "redlab/motion/path_gain_stability.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

// What one step of each integrator multiplies the error of e-dot = -K_p e by, at z = -K_p dt.
double eulerFactor(double z) {
  return 1.0 + z;
}
double rungeKutta4Factor(double z) {
  return 1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0;
}

TEST(PathGainStability, TheRk4BoundIsWhereItsStabilityFunctionReachesOne) {
  const double bound = rungeKutta4StabilityBound();
  EXPECT_GT(bound, 2.78);
  EXPECT_LT(bound, 2.79);
  EXPECT_NEAR(rungeKutta4Factor(-bound), 1.0, 1e-14);
  // Inside the interval the error shrinks at every step, beyond it it grows; nowhere on the
  // real line does the factor reach -1, so this is the whole interval.
  for (double x = 0.01; x < bound - 1e-9; x += 0.01)
    EXPECT_LT(std::abs(rungeKutta4Factor(-x)), 1.0) << x;
  for (double x = bound + 1e-6; x < 6.0; x += 0.01)
    EXPECT_GT(std::abs(rungeKutta4Factor(-x)), 1.0) << x;
  for (double z = -10.0; z < 10.0; z += 0.001)
    EXPECT_GT(rungeKutta4Factor(z), 0.0) << z;
}

TEST(PathGainStability, EachIntegratorsBoundIsItsOwn) {
  EXPECT_EQ(pathGainStabilityBound(Integrator::Euler), 2.0);
  EXPECT_EQ(pathGainStabilityBound(Integrator::RungeKutta4), rungeKutta4StabilityBound());
  EXPECT_LT(std::abs(eulerFactor(-1.999)), 1.0);
  EXPECT_GE(std::abs(eulerFactor(-2.0)), 1.0);
}

TEST(PathGainStability, PlansAtOrPastTheBoundAreRefusedWithTheirFigures) {
  // The shipped circle: K_p = 10 1/s, T = 25 s, N = 5000, so K_p dt = 0.05.
  TrajectoryPlan plan = samples::shipped("cyclic-repeatability").plan;
  EXPECT_DOUBLE_EQ(pathGainStep(plan), 0.05);
  EXPECT_EQ(pathGainProblem(plan), "");
  plan.intervals = 125;  // K_p dt = 2 exactly: Euler no longer damps the error
  EXPECT_EQ(pathGainProblem(plan), "K_p\u00b7\u0394t = 2 \u2265 2; lower path_gain or raise N");
  plan.integrator = Integrator::RungeKutta4;
  EXPECT_EQ(pathGainProblem(plan), "") << "RK4 is stable up to about 2.785";
  plan.intervals = 89;  // 2.809
  EXPECT_NE(pathGainProblem(plan).find("\u2265 2.78529"), std::string::npos)
      << pathGainProblem(plan);
  plan.intervals = 90;  // 2.778
  EXPECT_EQ(pathGainProblem(plan), "");
  // A line has no K_p: any gain goes.
  plan.path = TrajectoryPath{};
  plan.intervals = 1;
  EXPECT_EQ(pathGainProblem(plan), "");
}

// A PRR arm on a circle: the prismatic joint lets x follow any planned rate, so the path error
// obeys e_{k+1} = (1 - K_p dt) e_k closely and an unstable gain blows the run up.
Scenario prrCircle() {
  return parseScenario(R"({"version": 1, "name": "prr-circle", "arm": "PRR",
      "initial_posture": [0, 0.5, 0.5], "method": {"name": "pinv"},
      "path": {"type": "circle", "centre": [0.8, 0.6], "cycles": 1},
      "trajectory": {"period": 10, "intervals": 1000, "path_gain": 10}})",
                       "<test>");
}

TEST(PathGainStability, ARunPastTheBoundStopsAsDivergedAndSaysWhy) {
  Scenario s = prrCircle();
  const TrajectoryResult stable = runTrajectory(s);
  EXPECT_FALSE(stable.failed) << stable.message;
  EXPECT_FALSE(stable.diverged);
  // K_p dt = 2.5 (readers refuse it; code may still ask): the error grows by 1.5 each step.
  s.plan.pathGain = 250.0;
  const TrajectoryResult run = runTrajectory(s);
  ASSERT_TRUE(run.diverged);
  EXPECT_TRUE(run.failed);
  EXPECT_LT(run.recordedSteps, 200) << "1.5^k passes 1e6 long before the end";
  EXPECT_EQ(run.message.rfind("diverged at step ", 0), 0u) << run.message;
  EXPECT_NE(run.message.find(": " + pathGainProblem(s.plan)), std::string::npos) << run.message;
  // The history ends at the last posture within the bound, so every recorded number is finite.
  EXPECT_TRUE(run.history.q().allFinite());
  EXPECT_LE(run.history.q().cwiseAbs().maxCoeff(), kDivergedJointMagnitude);
  EXPECT_TRUE(std::isfinite(run.residual));
}

TEST(PathGainStability, WithAStableGainTheCauseIsTheJointThatPassedTheBound) {
  // A line from a slide pushed past the bound: no gain to blame, so the joint is named.
  Scenario s = parseScenario(R"({"version": 1, "name": "far", "arm": "PRR",
      "initial_posture": [2e6, 0.5, 0.5], "target": [1.25, 0.25], "method": {"name": "dls"}})",
                             "<test>");
  const TrajectoryResult run = runTrajectory(s);
  ASSERT_TRUE(run.diverged) << run.message;
  EXPECT_EQ(run.recordedSteps, 1);
  EXPECT_EQ(run.message.rfind("diverged at step 1: |q1| = ", 0), 0u) << run.message;
  EXPECT_NE(run.message.find(" m passed the bound 1e+06"), std::string::npos) << run.message;
}

}  // namespace
}  // namespace redlab
