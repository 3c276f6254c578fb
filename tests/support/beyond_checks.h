#pragma once
/// \file
/// Seeded random problems for the property tests of the methods beyond chapter 2: R and P
/// arms of n = 3 ... 30 joints at postures where J_e is well conditioned, and a reference
/// pseudo-inverse formed independently of the solvers (complete orthogonal decomposition).

#include <cstdint>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/QR>

#include "redlab/kinematics/kinematics.h"
#include "sample_arms.h"

namespace redlab::beyond {

/// Joint counts the property tests sweep.
inline std::vector<int> jointCounts() {
  std::vector<int> counts;
  for (int n = 3; n <= 30; ++n)
    counts.push_back(n);
  return counts;
}

/// One random problem: a mixed R/P arm, a posture and J_e (position task, m = 2).
struct RandomCase {
  ArmModel arm{};
  Eigen::VectorXd q{};
  Eigen::MatrixXd jacobian{};
  std::uint32_t seed{0};
};

/// A case for n joints drawn from `seed`, redrawn until sigma_min / sigma_max of J_e is at
/// least `conditionLimit` (0 accepts any posture).
inline RandomCase randomCase(int n, std::uint32_t seed, double conditionLimit = 0.02) {
  std::mt19937 rng(seed * 7919u + static_cast<std::uint32_t>(n));
  for (;;) {
    RandomCase c;
    c.seed = seed;
    c.arm = samples::randomArm(rng(), n);
    c.q = samples::randomPosture(c.arm, rng);
    endEffectorJacobian(c.arm, c.q, TaskSpace::Position, c.jacobian);
    if (conditionLimit <= 0.0 || samples::reciprocalCondition(c.jacobian) >= conditionLimit)
      return c;
  }
}

/// A^+ by a complete orthogonal decomposition, for well-conditioned A.
inline Eigen::MatrixXd referencePseudoInverse(const Eigen::MatrixXd& a) {
  return a.completeOrthogonalDecomposition().pseudoInverse();
}

}  // namespace redlab::beyond
