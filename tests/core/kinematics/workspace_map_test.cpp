// The workspace and singularity rasters on arms whose workspace is known:
// a 2R arm's annulus |l1 - l2| <= r <= l1 + l2 and the radii where its sigma_min is small, a
// 3R arm with limits against a fine Monte-Carlo estimate of its area, determinism and cancel.
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <random>
#include <vector>

#include <Eigen/SVD>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/kinematics/workspace_map.h"
#include "sample_arms.h"

namespace redlab {
namespace {

ArmModel revoluteArm(const std::vector<double>& lengths,
                     const std::vector<std::optional<JointLimits>>& limits = {}) {
  ArmModel arm;
  arm.name = "test arm";
  for (std::size_t i = 0; i < lengths.size(); ++i) {
    Joint joint;
    joint.type = JointType::Revolute;
    joint.length = lengths[i];
    if (i < limits.size())
      joint.limits = limits[i];
    arm.joints.push_back(joint);
  }
  return arm;
}

JointLimits limitsOf(double lower, double upper) {
  JointLimits limits;
  limits.lower = lower;
  limits.upper = upper;
  return limits;
}

TEST(WorkspaceMap, TwoLinksReachTheirAnnulusToWithinACell) {
  for (const auto& lengths : {std::vector<double>{1.0, 0.6}, std::vector<double>{0.5, 0.5},
                              std::vector<double>{0.3, 0.9}}) {
    const ArmModel arm = revoluteArm(lengths);
    WorkspaceMapOptions options;
    options.cells = 200;
    const WorkspaceMap map = computeWorkspaceMap(arm, options);
    ASSERT_TRUE(map.complete);
    const double inner = std::abs(lengths[0] - lengths[1]);
    const double outer = lengths[0] + lengths[1];
    const double h = map.cellSize;
    int misclassified = 0;
    for (int j = 0; j < map.cells; ++j)
      for (int i = 0; i < map.cells; ++i) {
        const double r = map.cellCentre(i, j).norm();
        const bool marked = map.reachable[static_cast<std::size_t>(map.index(i, j))] != 0;
        const bool inside = r > inner + h && r < outer - h;
        const bool outside = r < inner - h || r > outer + h;
        if ((inside && !marked) || (outside && marked))
          ++misclassified;
      }
    EXPECT_EQ(misclassified, 0) << lengths[0] << ", " << lengths[1];
  }
}

// sigma_min(J_e) of a 2R arm whose tip is r from the base (it depends on q2 alone).
double twoLinkSigmaMin(double l1, double l2, double r) {
  const double c = std::clamp((r * r - l1 * l1 - l2 * l2) / (2 * l1 * l2), -1.0, 1.0);
  const Eigen::Vector2d q(0.0, std::acos(c));
  const ArmModel arm = revoluteArm({l1, l2});
  const Eigen::MatrixXd jacobian = endEffectorJacobian(arm, q, TaskSpace::Position);
  return jacobian.jacobiSvd().singularValues().minCoeff();
}

TEST(WorkspaceMap, TwoLinksAreSingularNearBothRimsAndNowhereElse) {
  const double l1 = 1.0, l2 = 0.6;
  WorkspaceMapOptions options;
  options.cells = 160;
  options.singularityThreshold = 0.15;
  const WorkspaceMap map = computeWorkspaceMap(revoluteArm({l1, l2}), options);
  const double h = map.cellSize;
  int wrong = 0, singular = 0;
  for (int j = 0; j < map.cells; ++j)
    for (int i = 0; i < map.cells; ++i) {
      const std::size_t k = static_cast<std::size_t>(map.index(i, j));
      const double r = map.cellCentre(i, j).norm();
      if (r < 0.4 + h || r > 1.6 - h)
        continue;  // the rims themselves, where the reachable test already decides
      // sigma_min over the radii within a cell of the centre.
      double lowest = 1e9, highest = 0.0;
      for (int s = -10; s <= 10; ++s) {
        const double sigma = twoLinkSigmaMin(l1, l2, r + 0.1 * s * h);
        lowest = std::min(lowest, sigma);
        highest = std::max(highest, sigma);
      }
      singular += map.singular[k];
      EXPECT_LE(map.singular[k], map.reachable[k]);
      if ((highest < options.singularityThreshold && !map.singular[k]) ||
          (lowest > options.singularityThreshold && map.singular[k]))
        ++wrong;
    }
  EXPECT_GT(singular, 100);
  EXPECT_EQ(wrong, 0);
}

// An angle moved into [lower, lower + 2 pi).
double wrapFrom(double angle, double lower) {
  const double turn = 2.0 * kPi;
  return lower + std::fmod(std::fmod(angle - lower, turn) + turn, turn);
}

// Whether the 3R arm with limits reaches p: joint 1 scanned in steps of 2e-3 rad, the last
// two joints solved in closed form (both elbow branches) and checked against their limits.
bool threeLinkReaches(const std::vector<double>& l, const std::vector<JointLimits>& limits,
                      const Eigen::Vector2d& p) {
  const double radius = p.norm();
  if (radius > l[0] + l[1] + l[2])
    return false;
  const int steps = static_cast<int>((limits[0].upper - limits[0].lower) / 2e-3) + 1;
  const double delta = (limits[0].upper - limits[0].lower) / (steps - 1);
  for (int k = 0; k < steps; ++k) {
    const double q1 = limits[0].lower + k * delta;
    // w: p in the frame of joint 2.
    const double c = std::cos(q1), s = std::sin(q1);
    const Eigen::Vector2d w(c * p.x() + s * p.y() - l[0], -s * p.x() + c * p.y());
    const double cos3 = (w.squaredNorm() - l[1] * l[1] - l[2] * l[2]) / (2 * l[1] * l[2]);
    if (cos3 < -1.0 || cos3 > 1.0)
      continue;
    for (double sign : {1.0, -1.0}) {
      const double q3 = sign * std::acos(cos3);
      if (q3 < limits[2].lower || q3 > limits[2].upper)
        continue;
      const double q2 =
          std::atan2(w.y(), w.x()) - std::atan2(l[2] * std::sin(q3), l[1] + l[2] * std::cos(q3));
      if (wrapFrom(q2, limits[1].lower) <= limits[1].upper)
        return true;
    }
  }
  return false;
}

TEST(WorkspaceMap, ThreeLinksWithLimitsMatchAMonteCarloArea) {
  const std::vector<double> lengths{1.0, 0.7, 0.5};
  const std::vector<JointLimits> limits{limitsOf(-1.0, 2.0), limitsOf(-2.0, 2.0),
                                        limitsOf(-1.5, 1.0)};
  const ArmModel arm = revoluteArm(lengths, {limits[0], limits[1], limits[2]});
  const WorkspaceMap map = computeWorkspaceMap(arm);
  ASSERT_TRUE(map.complete);

  // Monte-Carlo over the square around the reach disc, one uniform point per stratum of a
  // 150 x 150 grid (stratified, so the estimate's spread is far below 1 %), each tested by
  // inverse kinematics.
  constexpr int kStrata = 150;
  const double side = 2.0 * map.reach;
  const double stratum = side / kStrata;
  std::mt19937 rng(2024);
  int inside = 0;
  for (int j = 0; j < kStrata; ++j)
    for (int i = 0; i < kStrata; ++i) {
      const Eigen::Vector2d p(-map.reach + (i + samples::uniform(rng, 0.0, 1.0)) * stratum,
                              -map.reach + (j + samples::uniform(rng, 0.0, 1.0)) * stratum);
      inside += threeLinkReaches(lengths, limits, p) ? 1 : 0;
    }
  const double monteCarlo = side * side * inside / (kStrata * kStrata);
  EXPECT_NEAR(map.reachableArea(), monteCarlo, 0.01 * monteCarlo);

  // Every posture within the limits puts the tip in a marked cell or next to one.
  Eigen::VectorXd q(3);
  for (int s = 0; s < 20000; ++s) {
    q << samples::uniform(rng, -1.0, 2.0), samples::uniform(rng, -2.0, 2.0),
        samples::uniform(rng, -1.5, 1.0);
    const int c = map.cellAt(forwardKinematics(arm, q, TaskSpace::Position).head<2>());
    ASSERT_GE(c, 0);
    bool near = false;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int column = c % map.cells + di, row = c / map.cells + dj;
        if (column >= 0 && row >= 0 && column < map.cells && row < map.cells)
          near = near || map.reachable[static_cast<std::size_t>(map.index(column, row))];
      }
    EXPECT_TRUE(near) << q.transpose();
  }
}

TEST(WorkspaceMap, IsDeterministicAndCanBeCancelled) {
  const ArmModel arm = revoluteArm(std::vector<double>(5, 0.3), {limitsOf(-1, 1), limitsOf(-2, 2),
                                                                 std::nullopt, limitsOf(-1, 2)});
  WorkspaceMapOptions options;
  options.cells = 64;
  const WorkspaceMap a = computeWorkspaceMap(arm, options);
  const WorkspaceMap b = computeWorkspaceMap(arm, options);
  EXPECT_TRUE(a.complete);
  EXPECT_EQ(a.reachable, b.reachable);
  EXPECT_EQ(a.singular, b.singular);
  const std::atomic<bool> stop{true};
  const WorkspaceMap stopped = computeWorkspaceMap(arm, options, &stop);
  EXPECT_FALSE(stopped.complete);
  EXPECT_TRUE(stopped.reachable.empty());
  options.cells = 2;
  EXPECT_THROW(computeWorkspaceMap(arm, options), std::invalid_argument);
}

TEST(WorkspaceMap, APrismaticArmUsesItsSlideLimits) {
  // The PRR preset's slide has no limits: the map takes the documented travel.
  ArmModel arm = *presetArm("PRR");
  arm.joints[0].limits = limitsOf(-0.5, 0.5);
  WorkspaceMapOptions options;
  options.cells = 128;
  const WorkspaceMap map = computeWorkspaceMap(arm, options);
  // The slide along x1 carries a disc of radius 1: the union is a stadium of area 2 + pi.
  EXPECT_NEAR(map.reachableArea(), 2.0 + kPi, 0.02 * (2.0 + kPi));
}

}  // namespace
}  // namespace redlab
