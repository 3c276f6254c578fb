// The run report (run_report.h): what a RunReporter sums while a run streams is what the kept
// history holds, the drift is one norm over metres and radians, and a polyline back on x_1 is
// one cycle with the drift of a circle of one cycle.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/comparison.h"
#include "redlab/motion/run_report.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::shipped;

// The report of a run streamed with nothing kept, as the CLI runs it.
RunReport streamedReport(const Scenario& s) {
  RunReporter reporter(s.problem, s.plan, s.obstacles);
  TrajectoryRecording streaming;
  streaming.keepEveryStep = false;
  streaming.onStep = [&](const TrajectoryHistory& history, int column, int index) {
    reporter.add(history, column, index);
    return true;
  };
  return reporter.finish(runTrajectory(s.problem, s.plan, s.obstacles, streaming));
}

void expectSameReport(const RunReport& a, const RunReport& b) {
  EXPECT_EQ(a.recordedSteps, b.recordedSteps);
  EXPECT_EQ(a.maxPathError, b.maxPathError);
  EXPECT_EQ(a.endError, b.endError);
  EXPECT_EQ(a.cycleDrift, b.cycleDrift);
  ASSERT_EQ(a.cyclePostures.size(), b.cyclePostures.size());
  for (std::size_t c = 0; c < a.cyclePostures.size(); ++c)
    EXPECT_EQ(a.cyclePostures[c], b.cyclePostures[c]);
  EXPECT_EQ(a.contacts.collidingSteps, b.contacts.collidingSteps);
  EXPECT_EQ(a.contacts.touchCount, b.contacts.touchCount);
  EXPECT_EQ(a.contacts.minClearance, b.contacts.minClearance);
  EXPECT_EQ(a.soiSteps, b.soiSteps);
  EXPECT_EQ(a.limitViolationSteps, b.limitViolationSteps);
  EXPECT_EQ(a.maxJointRate, b.maxJointRate);
  EXPECT_EQ(a.activeTaskSteps, b.activeTaskSteps);
}

TEST(RunReport, AStreamedRunReportsWhatItsKeptHistoryHolds) {
  for (const char* name : {"example-2.9", "cyclic-repeatability", "compare-sns-dls"}) {
    SCOPED_TRACE(name);
    const Scenario s = shipped(name);
    const TrajectoryResult kept = runTrajectory(s);
    const RunReport whole = reportRun(s.problem, s.plan, s.obstacles, kept);
    expectSameReport(streamedReport(s), whole);
    // The figures are those of the history, column by column.
    const TrajectoryHistory& history = kept.history;
    EXPECT_EQ(whole.maxJointRate, history.jointRates().cwiseAbs().maxCoeff());
    EXPECT_EQ(whole.maxPathError, history.pathDeviation().maxCoeff());
    EXPECT_EQ(whole.endError, kept.residual);
    const RunCollisionSummary bodies = checkTrajectory(s.problem.model, kept, s.obstacles);
    if (!s.obstacles.empty()) {
      EXPECT_EQ(whole.contacts.collidingSteps, bodies.collidingSteps);
      EXPECT_EQ(whole.soiSteps, stepsInsideSurfaceOfInfluence(s.problem.model, kept, s.obstacles));
    }
    int outside = 0;
    for (int k = 0; k < history.steps(); ++k)
      outside += jointsOutsideLimits(s.problem.model, history.q().col(k)) > 0 ? 1 : 0;
    EXPECT_EQ(whole.limitViolationSteps, outside);
    EXPECT_EQ(whole.saturation.has_value(), recordsSaturation(s.problem));
  }
}

TEST(RunReport, ACircleReportsOneDriftPerCycleFromQ1) {
  const Scenario s = shipped("cyclic-repeatability");
  const TrajectoryResult kept = runTrajectory(s);
  const RunReport report = reportRun(s.problem, s.plan, s.obstacles, kept);
  const int cycles = s.plan.path.cycles;
  EXPECT_EQ(report.cycles, cycles);
  EXPECT_FALSE(report.closedPath);
  ASSERT_EQ(static_cast<int>(report.cycleDrift.size()), cycles);
  const Eigen::VectorXd q1 = kept.history.q().col(0);
  for (int c = 1; c <= cycles; ++c) {
    const Eigen::VectorXd q = kept.history.q().col(c * s.plan.intervals / cycles);
    EXPECT_EQ(report.cyclePostures[c - 1], q);
    EXPECT_EQ(report.cycleDrift[c - 1], (q - q1).norm());
  }
}

TEST(RunReport, TheDriftIsOneNormOverMetresAndRadians) {
  // The PRR arm: q1 slides (m), q2 and q3 turn (rad); 0.3 m and 0.4 rad make a drift of 0.5.
  const Eigen::Vector3d q1(0.1, 0.2, 0.3);
  EXPECT_DOUBLE_EQ(jointDrift(q1 + Eigen::Vector3d(0.3, 0.4, 0.0), q1), 0.5);
  EXPECT_EQ(jointDrift(q1, q1), 0.0);
}

TEST(RunReport, APolylineBackOnItsStartIsOneCycle) {
  Scenario s = shipped("draw-a-path");
  const Eigen::Vector2d start =
      forwardKinematics(s.problem.model, s.plan.initialPosture, TaskSpace::Position).head<2>();
  EXPECT_FALSE(isClosedPath(s.plan.path, start)) << "the shipped path is open";
  const RunReport open = reportRun(s.problem, s.plan, s.obstacles, runTrajectory(s));
  EXPECT_EQ(open.cycles, 0);
  EXPECT_TRUE(open.cycleDrift.empty());

  s.plan.path.points.push_back(start + Eigen::Vector2d(0.5 * kClosedPathGap, 0.0));
  EXPECT_TRUE(isClosedPath(s.plan.path, start));
  const TrajectoryResult run = runTrajectory(s);
  const RunReport closed = reportRun(s.problem, s.plan, s.obstacles, run);
  EXPECT_TRUE(closed.closedPath);
  EXPECT_EQ(closed.cycles, 1);
  ASSERT_EQ(closed.cyclePostures.size(), 1u);
  EXPECT_EQ(closed.cyclePostures[0], run.finalPosture());
  EXPECT_EQ(closed.cycleDrift[0], jointDrift(run.finalPosture(), s.plan.initialPosture));

  TrajectoryPath apart = s.plan.path;
  apart.points.back() = start + Eigen::Vector2d(2.0 * kClosedPathGap, 0.0);
  EXPECT_FALSE(isClosedPath(apart, start));
  TrajectoryPath circle;
  circle.type = PathType::Circle;
  EXPECT_FALSE(isClosedPath(circle, start)) << "a circle counts its own cycles";
}

}  // namespace
}  // namespace redlab
