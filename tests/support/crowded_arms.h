#pragma once
/// \file
/// Long arms among many obstacles, built in code, that the benchmarks time and the broad
/// phase's tests run against a brute-force reference: one definition for both.

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/environment/environment.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/redundancy_problem.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/trajectory.h"

namespace redlab::samples {

/// A problem, its plan and the obstacles it runs among.
struct CrowdedArm {
  RedundancyProblem problem;
  TrajectoryPlan plan;
  std::vector<Obstacle> obstacles;
};

/// n revolute links, 2 m long in all, curled by 1.2 rad into an arc in the first quadrant,
/// moving the tip to (0.8, 1.4) under configuration control (W_e = I, W_v = 0.1 I, alpha = 3).
/// The avoidance task (weight 1000, every link guarded) is added only when obstacles follow.
inline CrowdedArm curledArm(int links) {
  CrowdedArm arm;
  RedundancyProblem& problem = arm.problem;
  problem.model.name = std::to_string(links) + "R";
  for (int i = 0; i < links; ++i)
    problem.model.joints.push_back({JointType::Revolute, 2.0 / links, {}});
  problem.settings.method = Method::ConfigurationControl;
  problem.settings.mainWeights = Eigen::VectorXd::Ones(2);
  problem.settings.dampingWeights = Eigen::VectorXd::Constant(links, 0.1);

  TrajectoryPlan& plan = arm.plan;
  plan.initialPosture = Eigen::VectorXd::Constant(links, 1.2 / std::max(links - 1, 1));
  plan.initialPosture[0] = 0.0;
  plan.target = Eigen::Vector2d(0.8, 1.4);
  plan.deceleration = 3.0;
  return arm;
}

inline void guardEveryLink(CrowdedArm& arm) {
  if (!arm.obstacles.empty())
    arm.problem.tasks.push_back(std::make_shared<ObstacleAvoidanceTask>(1000.0));
}

/// curledArm() past `obstacleCount` obstacles of radius 0.1 m that sit 0.08 m outside the
/// straight path of the tip, spread from 10 % to 90 % of it, so the links brush their surfaces
/// of influence and switch the avoidance task on, yet every variant still reaches the target.
inline CrowdedArm guardedArm(int links, int obstacleCount) {
  CrowdedArm arm = curledArm(links);
  const Eigen::Vector2d start =
      forwardKinematics(arm.problem.model, arm.plan.initialPosture, TaskSpace::Position);
  const Eigen::Vector2d path = Eigen::Vector2d(arm.plan.target) - start;
  Eigen::Vector2d outward(path.y(), -path.x());
  outward.normalize();
  if (outward.dot(start) < 0.0)
    outward = -outward;
  for (int j = 0; j < obstacleCount; ++j) {
    const double share = obstacleCount > 1 ? static_cast<double>(j) / (obstacleCount - 1) : 0.5;
    Obstacle obstacle;
    obstacle.centre = start + (0.1 + 0.8 * share) * path + 0.08 * outward;
    obstacle.radius = 0.1;
    arm.obstacles.push_back(obstacle);
  }
  guardEveryLink(arm);
  return arm;
}

/// The room of armInRoom(): an 8 x 8 grid of obstacles of radius 0.1 m at a pitch of 0.5 m,
/// centred on the base and shifted by kRoomGridShift.
inline constexpr int kRoomLinks = 32;
inline constexpr int kRoomGrid = 8;
inline constexpr double kRoomPitch = 0.5;
inline constexpr double kRoomObstacleRadius = 0.1;
inline const Eigen::Vector2d kRoomGridShift(0.45, 0.09);

/// curledArm(kRoomLinks) with the 64 obstacles of the room spread over its workspace (the
/// square [-2, 2]^2 around the disc of radius 2 m it reaches), or without them. The shift keeps
/// the start posture and the tip's straight path 0.11 m from every centre, outside every
/// surface of influence.
inline CrowdedArm armInRoom(bool withObstacles) {
  CrowdedArm arm = curledArm(kRoomLinks);
  if (!withObstacles)
    return arm;
  const double first = -0.5 * kRoomPitch * (kRoomGrid - 1);
  for (int i = 0; i < kRoomGrid; ++i) {
    for (int j = 0; j < kRoomGrid; ++j) {
      Obstacle obstacle;
      obstacle.centre =
          Eigen::Vector2d(first + kRoomPitch * i, first + kRoomPitch * j) + kRoomGridShift;
      obstacle.radius = kRoomObstacleRadius;
      arm.obstacles.push_back(obstacle);
    }
  }
  guardEveryLink(arm);
  return arm;
}

}  // namespace redlab::samples
