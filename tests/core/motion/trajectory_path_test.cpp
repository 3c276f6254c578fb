// Paths other than the straight line: x_d(t) and x-dot_d(t) of a polyline and a
// circle against hand values and finite differences, the vertex and end rules, the checks,
// and the runs that track them with x-dot_d + K_p (x_d - x), with Euler and with RK4.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/trajectory.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

TrajectoryPath polyline(std::vector<Eigen::Vector2d> points) {
  TrajectoryPath path;
  path.type = PathType::Polyline;
  path.points = std::move(points);
  return path;
}

TrajectoryPath circle(const Eigen::Vector2d& centre, int cycles,
                      CircleDirection direction = CircleDirection::CounterClockwise) {
  TrajectoryPath path;
  path.type = PathType::Circle;
  path.centre = centre;
  path.cycles = cycles;
  path.direction = direction;
  return path;
}

void expectVector(const Eigen::Vector2d& actual, double x, double y, double tolerance) {
  EXPECT_NEAR(actual.x(), x, tolerance);
  EXPECT_NEAR(actual.y(), y, tolerance);
}

// -- x_d and x-dot_d ------------------------------------------------------------------------

TEST(PathReference, PolylineMovesAtConstantSpeedAlongItsArcLength) {
  // Start (0, 0), then (3, 0), then (3, 4): L = 7 m over T = 14 s, so 0.5 m/s throughout.
  const PathReference path(polyline({{3.0, 0.0}, {3.0, 4.0}}), Eigen::Vector2d::Zero(), 14.0);
  EXPECT_DOUBLE_EQ(path.length(), 7.0);
  expectVector(path.position(0.0), 0.0, 0.0, 0.0);
  expectVector(path.position(2.0), 1.0, 0.0, 1e-15);
  expectVector(path.velocity(2.0), 0.5, 0.0, 1e-15);
  expectVector(path.position(10.0), 3.0, 2.0, 1e-15);
  expectVector(path.velocity(10.0), 0.0, 0.5, 1e-15);
  expectVector(path.end(), 3.0, 4.0, 0.0);
}

TEST(PathReference, AtAVertexTheSegmentThatStartsThereAndAtTheEndTheLastSegment) {
  const PathReference path(polyline({{3.0, 0.0}, {3.0, 4.0}}), Eigen::Vector2d::Zero(), 7.0);
  // t = 3 s is exactly the vertex (3, 0): the velocity is the second segment's.
  expectVector(path.position(3.0), 3.0, 0.0, 0.0);
  expectVector(path.velocity(3.0), 0.0, 1.0, 0.0);
  // Just before it, the first segment's.
  expectVector(path.velocity(2.999999), 1.0, 0.0, 0.0);
  // At t = T no segment starts: the last one's velocity, at the last point.
  expectVector(path.position(7.0), 3.0, 4.0, 0.0);
  expectVector(path.velocity(7.0), 0.0, 1.0, 0.0);
  // Outside [0, T] the path holds its ends.
  expectVector(path.position(8.0), 3.0, 4.0, 0.0);
}

TEST(PathReference, ZeroLengthSegmentsAreSkipped) {
  // A repeated point and a first point at the start: both segments have no length.
  const PathReference path(polyline({{0.0, 0.0}, {2.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}, {2.0, 2.0}}),
                           Eigen::Vector2d::Zero(), 4.0);
  expectVector(path.velocity(0.0), 1.0, 0.0, 0.0);
  expectVector(path.velocity(2.0), 0.0, 1.0, 0.0);
  expectVector(path.velocity(4.0), 0.0, 1.0, 0.0);
  expectVector(path.position(4.0), 2.0, 2.0, 0.0);
}

TEST(PathReference, CircleHandValuesBothWays) {
  // rho = 1 around (1, 1), start (2, 1) at theta_0 = 0, one cycle in T = 4 s: omega = pi/2.
  const Eigen::Vector2d start(2.0, 1.0);
  const PathReference ccw(circle({1.0, 1.0}, 1), start, 4.0);
  expectVector(ccw.position(1.0), 1.0, 2.0, 1e-15);
  expectVector(ccw.velocity(1.0), -kPi / 2, 0.0, 1e-15);
  expectVector(ccw.position(2.0), 0.0, 1.0, 1e-15);
  expectVector(ccw.velocity(0.0), 0.0, kPi / 2, 1e-15);
  const PathReference cw(circle({1.0, 1.0}, 1, CircleDirection::Clockwise), start, 4.0);
  expectVector(cw.position(1.0), 1.0, 0.0, 1e-15);
  expectVector(cw.velocity(0.0), 0.0, -kPi / 2, 1e-15);
  EXPECT_NEAR(ccw.length(), 2 * kPi, 1e-14);
  // Two cycles: twice as fast, twice as long.
  const PathReference twice(circle({1.0, 1.0}, 2), start, 4.0);
  expectVector(twice.position(1.0), 0.0, 1.0, 1e-15);
  EXPECT_NEAR(twice.length(), 4 * kPi, 1e-14);
}

TEST(PathReference, CircleClosesAfterEveryCycle) {
  const Eigen::Vector2d start(0.7, -0.2);
  for (int cycles : {1, 3, 7}) {
    SCOPED_TRACE(cycles);
    const double period = 9.0;
    const PathReference path(circle({0.1, 0.4}, cycles), start, period);
    for (int c = 1; c <= cycles; ++c)
      EXPECT_LT((path.position(c * period / cycles) - start).norm(), 1e-13);
    EXPECT_LT((path.end() - start).norm(), 1e-13);
    // Halfway through a cycle it is across the circle, 2 rho away.
    const double rho = (start - Eigen::Vector2d(0.1, 0.4)).norm();
    EXPECT_NEAR((path.position(0.5 * period / cycles) - start).norm(), 2 * rho, 1e-14);
  }
}

TEST(PathReference, VelocityIsTheDerivativeOfThePosition) {
  std::mt19937 rng(1313);
  const Eigen::Vector2d start(0.3, 0.9);
  const PathReference round(circle({-0.2, 0.5}, 3, CircleDirection::Clockwise), start, 5.0);
  const PathReference bent(polyline({{1.0, 1.0}, {0.5, -0.5}, {-1.0, 0.2}}), start, 5.0);
  const double h = 1e-6;
  for (int i = 0; i < 200; ++i) {
    const double t = samples::uniform(rng, 0.01, 4.99);
    const Eigen::Vector2d circleDifference =
        (round.position(t + h) - round.position(t - h)) / (2 * h);
    EXPECT_LT((circleDifference - round.velocity(t)).norm(), 1e-7) << "circle, t = " << t;
    const Eigen::Vector2d polylineDifference =
        (bent.position(t + h) - bent.position(t - h)) / (2 * h);
    // Within h of a vertex the difference straddles two segments; elsewhere it is exact.
    if ((polylineDifference - bent.velocity(t)).norm() > 1e-6) {
      const Eigen::Vector2d before = bent.velocity(t - h);
      const Eigen::Vector2d after = bent.velocity(t + h);
      EXPECT_GT((before - after).norm(), 1e-3) << "polyline, t = " << t;
    }
  }
}

// -- checks -------------------------------------------------------------------------------

TEST(PathChecks, NameTheFieldAtFault) {
  const Eigen::Vector2d start(1.0, 0.0);
  const auto field = [&](const TrajectoryPath& path, int intervals = 100) {
    const auto issue = findPathIssue(path, start, intervals);
    return issue ? issue->field : std::string("fine");
  };
  EXPECT_EQ(field(TrajectoryPath{}), "fine");
  EXPECT_EQ(field(polyline({})), "path.points");
  EXPECT_EQ(field(polyline({start, start})), "path.points");
  EXPECT_EQ(field(polyline({{1.0, 0.5}})), "fine");
  EXPECT_EQ(field(circle(start, 1)), "path.centre");
  EXPECT_EQ(field(circle({0.0, 0.0}, 0)), "path.cycles");
  EXPECT_EQ(field(circle({0.0, 0.0}, 3)), "trajectory.intervals");
  EXPECT_EQ(field(circle({0.0, 0.0}, 3), 99), "fine");
  EXPECT_EQ(field(circle({0.0, 0.0}, 4)), "fine");
}

TEST(PathChecks, RunsRefuseAPoseTaskABadGainAndNNotAMultipleOfK) {
  Scenario s = samples::shipped("cyclic-repeatability");
  const auto refusal = [&](const RedundancyProblem& problem, const TrajectoryPlan& plan) {
    try {
      checkPlan(problem, plan);
    } catch (const std::invalid_argument& error) {
      return std::string(error.what());
    }
    return std::string();
  };
  EXPECT_EQ(refusal(s.problem, s.plan), "");
  TrajectoryPlan plan = s.plan;
  plan.intervals = 5001;
  EXPECT_EQ(refusal(s.problem, plan).rfind("trajectory.intervals: ", 0), 0u);
  for (double gain : {0.0, -1.0, 2e6, std::nan("")}) {
    plan = s.plan;
    plan.pathGain = gain;
    EXPECT_EQ(refusal(s.problem, plan).rfind("trajectory.path_gain ", 0), 0u) << gain;
  }
  RedundancyProblem pose = s.problem;
  pose.space = TaskSpace::PositionOrientation;
  plan = s.plan;
  plan.target = Eigen::Vector3d(1.0, 1.0, 0.0);
  EXPECT_EQ(refusal(pose, plan).rfind("path: ", 0), 0u);
  // alpha is not used along a path, so alpha > N is no reason to refuse it.
  plan = s.plan;
  plan.deceleration = 2.0 * plan.intervals;
  EXPECT_EQ(refusal(s.problem, plan), "");
}

// -- runs ---------------------------------------------------------------------------------

// A 3R arm on a circle, kept whole.
Scenario circleScene(Integrator integrator) {
  Scenario s = samples::shipped("cyclic-repeatability");
  s.plan.integrator = integrator;
  return s;
}

TEST(PathRun, StepThreePlansTheFeedForwardPlusTheGainTimesTheError) {
  for (Integrator integrator : {Integrator::Euler, Integrator::RungeKutta4}) {
    SCOPED_TRACE(static_cast<int>(integrator));
    Scenario s = circleScene(integrator);
    s.plan.intervals = 500;
    s.plan.path.cycles = 1;
    const TrajectoryResult run = runTrajectory(s);
    ASSERT_FALSE(run.failed) << run.message;
    ASSERT_EQ(run.size(), s.plan.intervals + 1);
    const Eigen::Vector2d start = run.history.x().col(0);
    const PathReference path(s.plan.path, start, s.plan.period);
    const double dt = s.plan.period / s.plan.intervals;
    for (int k = 0; k < run.size(); ++k) {
      const double t = k * dt;
      EXPECT_NEAR(run.history.time(k), t, 1e-12);
      const Eigen::Vector2d x = run.history.x().col(k);
      EXPECT_NEAR(run.history.pathDeviation(k), (x - path.position(t)).norm(), 1e-14);
      if (k == s.plan.intervals)
        break;  // nothing is planned at t = T
      const Eigen::Vector2d planned = path.velocity(t) + s.plan.pathGain * (path.position(t) - x);
      EXPECT_LT((Eigen::Vector2d(run.history.plannedVelocity().col(k)) - planned).norm(), 1e-12);
    }
    EXPECT_LT((run.goal - start).norm(), 1e-13);
    EXPECT_DOUBLE_EQ(run.residual,
                     (Eigen::Vector2d(run.finalTaskPosition().head<2>()) - run.goal).norm());
  }
}

TEST(PathRun, RungeKuttaTracksTheCircleFarCloserThanEuler) {
  const auto largestError = [](const TrajectoryResult& run) {
    return run.history.pathDeviation().maxCoeff();
  };
  const TrajectoryResult euler = runTrajectory(circleScene(Integrator::Euler));
  const TrajectoryResult rk4 = runTrajectory(circleScene(Integrator::RungeKutta4));
  ASSERT_FALSE(euler.failed || rk4.failed);
  // Euler lags by O(dt); RK4, whose stages see the path at their own times, by far less.
  EXPECT_LT(largestError(euler), 1e-3);
  EXPECT_LT(largestError(rk4), 1e-3 * largestError(euler));
}

TEST(PathRun, APolylineIsFollowedToItsLastPoint) {
  Scenario s = samples::shipped("draw-a-path");
  for (Integrator integrator : {Integrator::Euler, Integrator::RungeKutta4}) {
    s.plan.integrator = integrator;
    const TrajectoryResult run = runTrajectory(s);
    ASSERT_FALSE(run.failed) << run.message;
    const Eigen::Vector2d last = s.plan.path.points.back();
    EXPECT_EQ(run.goal, last);
    EXPECT_LT((Eigen::Vector2d(run.finalTaskPosition()) - last).norm(), 1e-3);
    // The corners cost a lag that K_p pulls back; it stays a fraction of the path's scale.
    EXPECT_LT(run.history.pathDeviation().maxCoeff(), 0.02);
  }
}

// -- cyclic repeatability (Klein and Huang) ------------------------------------------------

// |q - q_1| at the end of each cycle of the scene's run with `problem`.
std::vector<double> cycleDrift(const Scenario& s, const RedundancyProblem& problem) {
  const TrajectoryResult run = runTrajectory(problem, s.plan, s.obstacles);
  EXPECT_FALSE(run.failed) << run.message;
  const int perCycle = s.plan.intervals / s.plan.path.cycles;
  std::vector<double> drift;
  for (int c = 1; c <= s.plan.path.cycles && c * perCycle < run.size(); ++c)
    drift.push_back((run.history.q().col(c * perCycle) - s.plan.initialPosture).norm());
  return drift;
}

RedundancyProblem variant(const Scenario& s, const std::string& method) {
  for (const ScenarioVariant& v : s.variants)
    if (methodInfo(v.settings.method).key == method)
      return variantProblem(s, v);
  ADD_FAILURE() << "no variant " << method;
  return s.problem;
}

TEST(CyclicRepeatability, PseudoInverseAndDlsDriftMoreEveryCycle) {
  const Scenario s = circleScene(Integrator::Euler);
  ASSERT_EQ(s.problem.settings.method, Method::PseudoInverse);
  for (const RedundancyProblem& problem : {s.problem, variant(s, "dls")}) {
    const std::vector<double> drift = cycleDrift(s, problem);
    ASSERT_EQ(static_cast<int>(drift.size()), s.plan.path.cycles);
    // The end-effector closes its path, the joints do not come back, and the gap grows.
    EXPECT_GT(drift.front(), 1e-3);
    for (std::size_t c = 1; c < drift.size(); ++c)
      EXPECT_GT(drift[c], drift[c - 1] + 0.5 * drift.front()) << "cycle " << c + 1;
  }
}

TEST(CyclicRepeatability, AugmentedJacobianWithAHeldJointDoesNotDrift) {
  const Scenario euler = circleScene(Integrator::Euler);
  const std::vector<double> pinv = cycleDrift(euler, euler.problem);
  const std::vector<double> lag = cycleDrift(euler, variant(euler, "augmented"));
  ASSERT_EQ(lag.size(), pinv.size());
  // With Euler a small lag remains, the same at the end of every cycle.
  for (std::size_t c = 0; c < lag.size(); ++c) {
    EXPECT_LT(lag[c], 0.05 * pinv.front()) << "cycle " << c + 1;
    EXPECT_NEAR(lag[c], lag.front(), 0.01 * lag.front()) << "cycle " << c + 1;
  }
  const Scenario rk4 = circleScene(Integrator::RungeKutta4);
  for (double drift : cycleDrift(rk4, variant(rk4, "augmented")))
    EXPECT_LT(drift, 1e-6);
}

}  // namespace
}  // namespace redlab
