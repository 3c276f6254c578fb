#pragma once
/// \file
/// The part of a velocity solver's result that every method shares.

#include <string>

#include <Eigen/Core>

namespace redlab {

/// How a velocity solve ended.
enum class SolveStatus {
  Ok,                      ///< jointRates is the method's answer.
  SingularMatrix,          ///< The matrix the method inverts is singular (e.g. J J^T at rank < m).
  AlgorithmicSingularity,  ///< J_a is singular although J_e has full rank (Sec. 2.2.1.2).
  KinematicSingularity,    ///< J_a is singular because J_e itself lost rank.
  InvalidInput,            ///< NaN or infinite numbers, or sizes that do not fit the method.
};

/// Short lower-case name of a status, for printing.
const char* toString(SolveStatus status);

/// Fields every velocity solver reports. Solvers derive their own result struct from this one.
///
/// When status is not Ok, jointRates holds zeros of the right size (never NaN) and message says
/// why, so a caller can keep the last good posture and show the message.
struct VelocitySolution {
  Eigen::VectorXd jointRates{};      ///< q-dot (n).
  Eigen::VectorXd taskError{};       ///< e = J_e q-dot - x-dot^d (Eq. 2.51), m entries.
  Eigen::VectorXd singularValues{};  ///< Of J_e, when the method computed them; else empty.
  int rank{-1};                      ///< Rank of J_e when singular values were computed, else -1.
  bool metSingularity{false};        ///< J_e had rank < min(m, n) (only known with the SVD).
  SolveStatus status{SolveStatus::Ok};
  std::string message{};  ///< Empty on success.

  bool ok() const { return status == SolveStatus::Ok; }
};

}  // namespace redlab
