#pragma once
/// \file
/// Configuration control: weighted damped least squares over the main task and any number of
/// additional tasks (Eq. 2.55-2.59).

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/methods/solvers/velocity_solution.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab {

/// diag(W_v) of every joint when no damping weights are given: the damping of Example 2.5.
inline constexpr double kDefaultDampingWeight = 0.1;

/// Options of ConfigurationControlSolver. Weight matrices are diagonal and given by their
/// diagonals; empty vectors select the defaults.
struct ConfigurationControlOptions {
  Eigen::VectorXd mainWeights{};      ///< diag(W_e), m entries > 0; default all ones.
  Eigen::VectorXd dampingWeights{};   ///< diag(W_v), n entries >= 0; default kDefaultDampingWeight.
  bool computeSingularValues{false};  ///< Also compute the singular values and rank of J_e.
  bool keepMatrices{false};           ///< Store the n x n matrix of Eq. 2.59 and its inverse.
  /// Which linear system is factored. Both give the same q-dot (Woodbury identity); the task
  /// form is smaller when m + active rows < n and needs every diag(W_v) > 0.
  enum class Form { Automatic, JointSpace, TaskSpace } form{Form::Automatic};
};

/// Result of ConfigurationControlSolver.
struct ConfigurationControlResult : VelocitySolution {
  Eigen::VectorXd extraError{};  ///< J_c q-dot - z-dot^d over all stacked task rows (Eq. 2.63).
  int activeTaskRows{0};         ///< Rows with positive weight (k in Sec. 2.2.2.2).
  bool usedTaskSpaceForm{false};
  Eigen::MatrixXd normalMatrix{};   ///< J_e^T W_e J_e + J_c^T W_c J_c + W_v, with keepMatrices.
  Eigen::MatrixXd normalInverse{};  ///< Its inverse, with keepMatrices.
};

/// q-dot = (J_e^T W_e J_e + J_c^T W_c J_c + W_v)^-1 (J_e^T W_e x-dot + J_c^T W_c z-dot^d)
/// (Eq. 2.59). The additional task may have any number of rows; rows of weight zero are
/// inactive. With every diag(W_v) > 0 the matrix is positive definite and the solve never
/// fails; with zero damping a singular matrix is reported as SolveStatus::SingularMatrix.
class ConfigurationControlSolver {
 public:
  explicit ConfigurationControlSolver(ConfigurationControlOptions options = {});

  const ConfigurationControlOptions& options() const { return options_; }
  /// Throws std::invalid_argument for negative, non-finite or (W_e) non-positive weights.
  void setOptions(const ConfigurationControlOptions& options);

  /// `extra` may have zero rows (then this is weighted damped least squares). Throws
  /// std::invalid_argument when sizes disagree.
  void solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
             const TaskBlock& extra, ConfigurationControlResult& result);
  ConfigurationControlResult solve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                                   const TaskBlock& extra);

 private:
  double damping(int joint) const;
  // False when W_v > 0 already guarantees the joint-space matrix is far from singular.
  bool conditionCheckNeeded(int n) const;
  bool solveJointSpace(ConfigurationControlResult& result, int n);
  bool solveTaskSpace(ConfigurationControlResult& result);

  ConfigurationControlOptions options_;
  Eigen::VectorXd sqrtMainWeights_;  // sqrt(diag(W_e)); empty for the default ones
  double minDamping_{0.0};           // smallest and largest diag(W_v)
  double maxDamping_{0.0};
  Eigen::MatrixXd stacked_;      // sqrt(W) [J_e; active rows of J_c]
  Eigen::VectorXd stackedRate_;  // sqrt(W) [x-dot; z-dot^d]
  Eigen::MatrixXd scaled_;       // stacked_ W_v^-1, for the task-space form
  Eigen::MatrixXd normal_;
  Eigen::VectorXd rhs_;
  Eigen::MatrixXd taskGram_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd multiplier_;
  Eigen::MatrixXd conditionWorkspace_;
  Eigen::JacobiSVD<Eigen::MatrixXd> probe_;  // only for computeSingularValues
};

}  // namespace redlab
