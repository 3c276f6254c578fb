#pragma once
/// \file
/// Saturation in the null space, SNS (Flacco, De Luca and Khatib, "Control of redundant robots
/// under hard joint constraints: saturation in the null space", IEEE Trans. Robotics 31(3),
/// 2015), single task with joint-rate bounds, beyond chapter 2.

#include <vector>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/solvers/svd_inverse.h"
#include "redlab/methods/solvers/velocity_solution.h"

namespace redlab {

/// The joint-rate box lo <= q-dot <= hi of one step: +-qdot_max, and with `timeStep` > 0 also
/// hi_i <= (q_max,i - q_i)/dt and lo_i >= (q_min,i - q_i)/dt, so the step does not cross a
/// position limit (a missing limit leaves +-qdot_max,i). `timeStep` 0 uses the rate bounds
/// alone. Throws std::invalid_argument when sizes disagree.
void computeRateBox(const ArmModel& model, const Eigen::VectorXd& q,
                    const Eigen::VectorXd& rateLimits, double timeStep, Eigen::VectorXd& lower,
                    Eigen::VectorXd& upper);

/// Options of SaturationInNullSpaceSolver.
struct SaturationInNullSpaceOptions {
  double rankTolerance{-1.0};  ///< Of (J W)^+ and rank(J W); negative: as `pinv`.
  bool keepMatrices{false};    ///< Also store W and (J W)^+ of the answer.
};

/// Result of SaturationInNullSpaceSolver. Singular values and rank are those of J_e.
struct SaturationInNullSpaceResult : VelocitySolution {
  /// s in [0, 1]: J q-dot = s x-dot. Below 1 the task was slowed to stay in the box.
  double taskScale{1.0};
  std::vector<int> saturatedJoints{};  ///< 0-based, in the order they were saturated.
  int iterations{0};                   ///< Passes of the loop.
  Eigen::VectorXd lower{};             ///< The box used.
  Eigen::VectorXd upper{};
  // With keepMatrices:
  Eigen::VectorXd selection{};        ///< diag(W): 1 free, 0 saturated.
  Eigen::MatrixXd weightedInverse{};  ///< (J W)^+ (n x m).
};

/// Starting from W = I, q-dot_N = 0: q-dot = q-dot_N + (J W)^+ (x-dot - J q-dot_N). While a
/// rate leaves [lo, hi], the joint whose bound the scaled task reaches first (the critical one)
/// is saturated at its bound (W_jj = 0, q-dot_N,j = its bound) and the largest feasible task
/// scale seen is kept; when J W loses rank, the best scale and its saturation set are used:
/// q-dot = q-dot_N* + (J W*)^+ (s* x-dot - J q-dot_N*). lo <= q-dot <= hi holds on return
/// whenever 0 is in the box, and J q-dot = s x-dot.
class SaturationInNullSpaceSolver {
 public:
  explicit SaturationInNullSpaceSolver(SaturationInNullSpaceOptions options = {});

  const SaturationInNullSpaceOptions& options() const { return options_; }
  void setOptions(const SaturationInNullSpaceOptions& options) { options_ = options; }

  /// Throws std::invalid_argument when sizes disagree.
  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
             SaturationInNullSpaceResult& result);

 private:
  // q-dot = q-dot_N + (J W)^+ (scale x-dot - J q-dot_N), with the saturated rows of (J W)^+
  // exactly zero so that a saturated joint keeps its bound to the bit.
  template <typename Factor>
  void rateFor(const Factor& factor, const Eigen::MatrixXd& jacobian,
               const Eigen::VectorXd& taskRate, double scale, const Eigen::VectorXd& selection,
               const Eigen::VectorXd& nullRate, Eigen::VectorXd& out);
  // The saturation loop with `factor` as (J W)^+: the SVD in general, a closed form for two
  // rows. False when the factor declines a J W (then solve() runs the loop again with the SVD).
  template <typename Factor>
  bool saturate(Factor& factor, const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                SaturationInNullSpaceResult& result);
  // saturate() with the closed-form factor of a J of two rows (N columns, or Eigen::Dynamic)
  // and the task error; false when the factor declines J or a J W.
  template <int N>
  bool saturateTwoRows(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                       const Eigen::VectorXd& lower, const Eigen::VectorXd& upper,
                       SaturationInNullSpaceResult& result);

  SaturationInNullSpaceOptions options_;
  SvdInverse svd_;
  Eigen::MatrixXd weighted_;  // J W
  Eigen::VectorXd selection_, bestSelection_;
  Eigen::VectorXd nullRate_, bestNullRate_;
  Eigen::VectorXd residual_, rate_, taskPart_, rest_;
  std::vector<int> saturated_, bestSaturated_;
};

}  // namespace redlab
