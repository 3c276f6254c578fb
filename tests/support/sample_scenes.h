#pragma once
/// \file
/// Scenes built in code for the benchmarks of a live frame, shared by the core's session
/// benchmarks and the desktop app's frame benchmarks.

#include <cmath>

#include "redlab/kinematics/kinematics.h"
#include "redlab/scenario/scenario.h"

namespace redlab::samples {

/// The frame timings' worst case: 20 revolute links of 0.08 m curled into a gentle arc, 10
/// obstacles around it guarding every link (none on a link at the start), configuration control
/// with joint-limit and obstacle avoidance, the target a little way off.
inline Scenario twentyLinksTenObstacles() {
  constexpr double kTurn = 6.28318530717958647692;
  Scenario scenario;
  scenario.name = "bench-20x10";
  scenario.title = "20 links, 10 obstacles";
  ArmModel& model = scenario.problem.model;
  model.name = "R20";
  for (int i = 0; i < 20; ++i)
    model.joints.push_back(Joint{JointType::Revolute, 0.08, JointLimits{-2.5, 2.5, 0.2}});
  scenario.problem.settings.method = Method::ConfigurationControl;
  scenario.problem.settings.mainWeights = Eigen::Vector2d::Ones();
  scenario.problem.settings.dampingWeights = Eigen::VectorXd::Constant(20, 0.1);
  scenario.plan.initialPosture = Eigen::VectorXd::Constant(20, 0.06);
  const Eigen::Vector2d tip =
      forwardKinematics(model, scenario.plan.initialPosture, TaskSpace::Position);
  scenario.plan.target = tip + Eigen::Vector2d(-0.25, 0.2);
  for (int k = 0; k < 10; ++k) {
    Obstacle obstacle;
    const double angle = kTurn * k / 10.0;
    obstacle.centre = Eigen::Vector2d(0.8 + 1.1 * std::cos(angle), 0.6 + 1.1 * std::sin(angle));
    obstacle.radius = 0.08;
    scenario.obstacles.push_back(obstacle);
  }
  ScenarioTask limits;
  limits.type = ScenarioTask::Type::JointLimits;
  ScenarioTask avoid;
  avoid.type = ScenarioTask::Type::Obstacles;
  avoid.weight = 1000.0;
  avoid.recoveryGain = 2.0;
  scenario.tasks = {limits, avoid};
  rebuildScenarioProblem(scenario);
  return scenario;
}

/// A target that circles (0.9, 0.9) m with radius 0.3 m once every 240 frames, so that every
/// frame moves the arm.
inline Eigen::Vector2d circlingTarget(int frame) {
  constexpr double kTurn = 6.28318530717958647692;
  const double phase = kTurn * (frame % 240) / 240.0;
  return Eigen::Vector2d(0.9 + 0.3 * std::cos(phase), 0.9 + 0.3 * std::sin(phase));
}

}  // namespace redlab::samples
