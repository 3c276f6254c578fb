#pragma once
// What the kinematics tests share: the random-arm sizes and seeds, the finite-difference step
// and tolerance, and the PRR postures the chapter uses. Inline, in a named namespace, so that
// the test files of one unity batch see one definition.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "sample_arms.h"

namespace redlab::kinematics_checks {

/// Central-difference step for the Jacobian checks (m or rad).
inline constexpr double kStep = 1e-6;
/// Relative tolerance of an analytic Jacobian against central differences.
inline constexpr double kRelativeTolerance = 1e-7;

/// Joint counts of the random-arm properties: every n from 3 to 30, and one long arm.
inline std::vector<int> jointCounts() {
  std::vector<int> counts;
  for (int n = 3; n <= 30; ++n)
    counts.push_back(n);
  counts.push_back(100);
  return counts;
}

/// The seed of the random arm with n joints, so that every run checks the same arms.
inline std::uint32_t seedFor(int n) {
  return 1000u + static_cast<std::uint32_t>(n);
}

/// Tolerance for comparing an analytic Jacobian with central differences.
inline double differenceTolerance(const Eigen::MatrixXd& jacobian) {
  return kRelativeTolerance * std::max(1.0, samples::maxAbs(jacobian));
}

/// The unit vector at `angle` (rad) from the x axis.
inline Eigen::Vector2d direction(double angle) {
  return {std::cos(angle), std::sin(angle)};
}

/// The postures the chapter uses for the PRR arm, and a few more.
inline std::vector<Eigen::VectorXd> prrPostures() {
  using samples::posture;
  return {posture(0.25, kPi / 12, kPi / 3), posture(0.25, kPi / 2, 0.0), posture(0.0, 0.5, 0.5),
          posture(0.0, 0.0, 0.0), posture(-0.7, -2.1, 2.9)};
}

}  // namespace redlab::kinematics_checks
