#pragma once
/// \file
/// One entry point for every velocity-level method of Sec. 2.2, chosen at run time. The CLI,
/// the position-level algorithm (Sec. 2.3, step 4) and the GUI all resolve rates through it.

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/kinematics/arm_model.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/solvers/augmented_jacobian.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "redlab/methods/solvers/null_space_projection.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/solvers/row_rank_pseudo_inverse.h"
#include "redlab/methods/solvers/saturation_in_null_space.h"
#include "redlab/methods/solvers/selectively_damped.h"
#include "redlab/methods/solvers/singularity_robust_priority.h"
#include "redlab/methods/solvers/task_priority.h"
#include "redlab/methods/solvers/weighted_least_norm.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab {

/// The qdot_max of every joint when sns is given none, in joint units per second.
inline constexpr double kDefaultRateBound = 1.0;

/// Parameters of every method in one place; each method reads the fields it needs.
struct ResolverSettings {
  Method method{Method::DampedLeastSquares};
  double lambda{0.1};  ///< lambda of damped least squares (Eq. 2.47)
  /// The null-space method's lambda: > 0 selects the damped inverse of Eq. 2.96 (Example 2.8),
  /// 0 the exact SVD pseudo-inverse.
  double nullSpaceLambda{0.0};
  double rankTolerance{-1.0};     ///< Of the SVD pseudo-inverse; negative is the default.
  Eigen::VectorXd mainWeights{};  ///< diag(W_e) for configuration control; empty: ones.
  Eigen::VectorXd
      dampingWeights{};  ///< diag(W_v) for configuration control; empty: kDefaultDampingWeight.
  /// The lambda of priority (damps (J_c P)^-1 only) and srpriority (both inverses).
  double priorityLambda{0.0};
  double gammaMax{kDefaultGammaMax};  ///< Bound on max |q-dot_j| of sdls.
  /// Symmetric joint-rate bounds qdot_max of sns, n entries > 0; empty: kDefaultRateBound.
  Eigen::VectorXd rateBounds{};
  bool computeSingularValues{false};  ///< Ask every method for the singular values of J_e.
  bool keepMatrices{false};           ///< Keep the method's matrices for display.
};

/// The union of what the methods report.
struct Resolution : VelocitySolution {
  Method method{Method::DampedLeastSquares};
  Eigen::VectorXd extraError{};       ///< J_c q-dot - z-dot^d when an additional task was given.
  Eigen::VectorXd particularRate{};   ///< Null-space method: J^+ x-dot.
  Eigen::VectorXd homogeneousRate{};  ///< Null-space method: (I - J^+ J) v.
  double determinant{0.0};            ///< Augmented Jacobian: det(J_a).
  int activeTaskRows{0};              ///< Configuration control: rows with weight > 0.
  /// priority: rank of J_c P; srpriority: rank of J_c; -1 for the other methods.
  int secondaryRank{-1};
  int secondaryRows{0};                ///< priority, srpriority: active rows of J_c.
  double taskScale{1.0};               ///< sns: J q-dot = s x-dot.
  std::vector<int> saturatedJoints{};  ///< sns: 0-based, in the order saturated.
  Eigen::VectorXd rateLower{};         ///< sns: the box lo <= q-dot <= hi used.
  Eigen::VectorXd rateUpper{};
  Eigen::VectorXd jointWeights{};     ///< wln: diag(W).
  Eigen::VectorXd limitGradient{};    ///< wln: dH/dq.
  Eigen::VectorXd directionBounds{};  ///< sdls: gamma_i per singular value.
  // With keepMatrices:
  Eigen::MatrixXd inverse{};    ///< J^+ (pinv, rowrank, nullspace), damped inverse, J_a^-1.
  Eigen::MatrixXd augmented{};  ///< J_a.
  Eigen::MatrixXd projector{};  ///< I - J^+ J (null-space method).
  Eigen::MatrixXd u{};          ///< SVD factors (pinv).
  Eigen::MatrixXd v{};
  Eigen::MatrixXd normalMatrix{};      ///< Configuration control: the matrix of Eq. 2.59.
  Eigen::MatrixXd projectedTask{};     ///< priority: J_c P.
  Eigen::MatrixXd projectedInverse{};  ///< priority: (J_c P)_lambda; srpriority: (J_c)_lambda.
  Eigen::VectorXd selection{};         ///< sns: diag(W), 1 free, 0 saturated.
};

/// Dispatches to the solver the settings name; keeps one workspace per method.
class VelocityResolver {
 public:
  explicit VelocityResolver(ResolverSettings settings = {});

  const ResolverSettings& settings() const { return settings_; }
  /// Throws std::invalid_argument (naming the parameter) for values no method accepts.
  void setSettings(const ResolverSettings& settings);

  /// Resolves J_e q-dot = x-dot with the chosen method. `extra` holds the additional tasks
  /// (zero rows for none; the augmented method needs exactly n - m rows). `secondary` is v of
  /// the null-space method (empty means zero). Throws std::invalid_argument on size mismatch.
  void resolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
               const TaskBlock& extra, const Eigen::VectorXd& secondary, Resolution& out);
  Resolution resolve(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                     const TaskBlock& extra = {}, const Eigen::VectorXd& secondary = {});

  /// Hands the methods that read the posture (wln, sns) the start of a step: q, the arm's
  /// limits and the step's length (0: none, as in `rates`). wln sets its weights from q and
  /// the previous call's |dH/dq|; sns sets its box. Every resolve() until the next call uses
  /// them, so an RK4 step keeps the weights of its start posture. Without a call wln uses
  /// W = I and sns +-qdot_max. Throws std::invalid_argument when qdot_max or q has the wrong
  /// size for the arm. Other methods ignore it.
  void beginStep(const ArmModel& model, const Eigen::VectorXd& q, double timeStep);
  /// Begins a step with wln's W and dH/dq given, as an earlier solve's Resolution holds them
  /// (jointWeights, limitGradient), instead of making them from a posture: W depends on the
  /// step before, so a step solved elsewhere (a live frame) is shown again with its own W.
  /// The next beginStep() compares with this gradient. Throws std::invalid_argument when the
  /// two sizes differ; weights that do not fit the next solve's joints leave it W = I.
  void beginStepWithWeights(const Eigen::VectorXd& weights, const Eigen::VectorXd& gradient);
  /// Forgets the previous step (wln's gradient), as at the start of a new run.
  void restartSteps();

 private:
  void resolveWeightedLeastNorm(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                                Resolution& out);
  void resolveSaturation(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                         Resolution& out);

  ResolverSettings settings_;
  PseudoInverseSolver pinv_;
  RowRankPseudoInverseSolver rowRank_;
  NullSpaceProjectionSolver nullSpace_;
  AugmentedJacobianSolver augmented_;
  DampedLeastSquaresSolver dls_;
  ConfigurationControlSolver config_;
  TaskPrioritySolver priority_;
  SingularityRobustPrioritySolver srPriority_;
  WeightedLeastNormSolver wln_;
  SelectivelyDampedSolver sdls_;
  SaturationInNullSpaceSolver sns_;
  PseudoInverseResult pinvResult_;
  RowRankResult rowRankResult_;
  NullSpaceProjectionResult nullSpaceResult_;
  AugmentedJacobianResult augmentedResult_;
  DampedLeastSquaresResult dlsResult_;
  ConfigurationControlResult configResult_;
  TaskPriorityResult priorityResult_;
  SingularityRobustPriorityResult srPriorityResult_;
  WeightedLeastNormResult wlnResult_;
  SelectivelyDampedResult sdlsResult_;
  SaturationInNullSpaceResult snsResult_;
  // The step state beginStep() sets.
  bool hasPosture_{false};
  JointLimitWeights limitWeights_;
  Eigen::VectorXd previousMagnitude_;
  bool hasPrevious_{false};
  Eigen::VectorXd rateLower_, rateUpper_;
  Eigen::VectorXd defaultRateBounds_;  // kDefaultRateBound per joint, kept to not allocate per step
  Eigen::VectorXd zeroSecondary_;
};

}  // namespace redlab
