// The figures of a lesson step agree with the scene's own run and solve: the instant nearest
// t, x = f(q), the error against the target or x_d(t), q-dot that meets x-dot.

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "redlab/kinematics/kinematics.h"
#include "redlab/lesson/lesson_figures.h"
#include "redlab/motion/trajectory.h"
#include "redlab/motion/trajectory_path.h"
#include "redlab/scenario/scenario.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using samples::shipped;

LessonStep stepAt(std::optional<double> time, std::optional<ResolverSettings> method = {}) {
  LessonStep step;
  step.title.english = "t";
  step.text.english = "t";
  step.state.time = time;
  step.state.method = std::move(method);
  return step;
}

TEST(LessonFigures, TrajectoryShowsTheInstantNearestT) {
  const Scenario scene = shipped("example-2.6");  // dls, T = 10 s, N = 1000
  const double dt = scene.plan.period / scene.plan.intervals;
  for (const double t : {0.0, 2.5, 6.0004, 6.0006, 10.0}) {
    const LessonFigures figures = lessonFigures(scene, stepAt(t));
    ASSERT_EQ(figures.mode, LessonMode::Trajectory);
    ASSERT_TRUE(figures.trajectory);
    const TrajectoryFigures& f = *figures.trajectory;
    EXPECT_LE(std::abs(f.time - t), 0.5 * dt + 1e-12) << t;
    EXPECT_NEAR(f.time, f.sample * dt, 1e-9) << t;
    const Eigen::VectorXd x = forwardKinematics(scene.problem.model, f.q, scene.problem.space);
    EXPECT_LT((x - f.x).norm(), 1e-12) << t;
    EXPECT_NEAR(f.errorMillimetres, 1e3 * (scene.plan.target - f.x).norm(), 1e-9) << t;
  }
}

TEST(LessonFigures, TheEndOfTheRunIsItsFinalPosture) {
  const Scenario scene = shipped("example-2.6");
  const TrajectoryResult run = runTrajectory(scene);
  const TrajectoryFigures f = *lessonFigures(scene, stepAt(scene.plan.period)).trajectory;
  EXPECT_EQ(f.sample, run.size() - 1);
  EXPECT_LT((f.q - run.finalPosture()).norm(), 1e-12);
  // The run's own residual |x_{N+1} - x^d|, in mm.
  EXPECT_NEAR(f.errorMillimetres, 1e3 * run.residual, 1e-9);
  EXPECT_FALSE(f.runFailed);
}

TEST(LessonFigures, TheStepsMethodRunsTheScene) {
  const Scenario scene = shipped("example-2.6");
  ResolverSettings pinv;
  pinv.method = Method::PseudoInverse;
  const TrajectoryFigures own = *lessonFigures(scene, stepAt(5.0)).trajectory;
  const TrajectoryFigures other = *lessonFigures(scene, stepAt(5.0, pinv)).trajectory;
  RedundancyProblem problem = scene.problem;
  problem.settings = pinv;
  const TrajectoryResult run = runTrajectory(problem, scene.plan, scene.obstacles);
  EXPECT_LT((other.q - run.history.q().col(other.sample)).norm(), 1e-12);
  EXPECT_GT((other.q - own.q).norm(), 1e-6);  // lambda = 0.1 damps the rates of the run
}

TEST(LessonFigures, AlongAPathTheErrorIsFromXdOfT) {
  const Scenario scene = shipped("draw-a-path");
  const TrajectoryFigures f = *lessonFigures(scene, stepAt(4.0)).trajectory;
  const Eigen::Vector2d start =
      forwardKinematics(scene.problem.model, scene.plan.initialPosture).head<2>();
  const Eigen::Vector2d desired =
      PathReference(scene.plan.path, start, scene.plan.period).position(f.time);
  EXPECT_LT((f.desired - desired).norm(), 1e-12);
  EXPECT_NEAR(f.errorMillimetres, 1e3 * (desired - f.x.head<2>()).norm(), 1e-9);
}

TEST(LessonFigures, RatesMeetTheVelocitySectionsXdot) {
  const Scenario scene = shipped("example-2.2a");  // pinv at a regular posture
  const LessonFigures figures = lessonFigures(scene, stepAt(std::nullopt));
  ASSERT_EQ(figures.mode, LessonMode::Rates);
  ASSERT_TRUE(figures.rates);
  const RatesFigures& f = *figures.rates;
  EXPECT_EQ(f.status, SolveStatus::Ok);
  const Eigen::MatrixXd jacobian = endEffectorJacobian(scene.problem.model, f.q);
  EXPECT_LT((jacobian * f.jointRates - scene.velocity->taskRate).norm(), 1e-12);
  // The least-norm solution lies in the row space of J_e: no part in its null space.
  const Eigen::MatrixXd projector =
      Eigen::MatrixXd::Identity(3, 3) -
      jacobian.transpose() * (jacobian * jacobian.transpose()).inverse() * jacobian;
  EXPECT_LT((projector * f.jointRates).norm(), 1e-12);
}

TEST(LessonFigures, LiveShowsTheInitialPosture) {
  const Scenario scene = shipped("example-2.6");
  LessonStep step = stepAt(std::nullopt);
  step.state.mode = LessonMode::Live;
  const LessonFigures figures = lessonFigures(scene, step);
  ASSERT_TRUE(figures.live);
  EXPECT_EQ(figures.live->q, scene.plan.initialPosture);
  EXPECT_LT((figures.live->x - forwardKinematics(scene.problem.model, figures.live->q)).norm(),
            1e-12);
}

TEST(LessonFigures, RatesNeedAVelocitySection) {
  const Scenario scene = shipped("example-2.6");
  EXPECT_THROW(velocityRates(scene, scene.problem.settings), std::invalid_argument);
}

}  // namespace
}  // namespace redlab
