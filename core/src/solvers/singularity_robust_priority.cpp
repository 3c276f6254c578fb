#include "redlab/solvers/singularity_robust_priority.h"

#include <algorithm>

#include "solvers/solver_support.h"

namespace redlab {

SingularityRobustPrioritySolver::SingularityRobustPrioritySolver(
    SingularityRobustPriorityOptions options) {
  setOptions(options);
}

void SingularityRobustPrioritySolver::setOptions(const SingularityRobustPriorityOptions& options) {
  detail::checkLambda(options.lambda, "the lambda of srpriority");
  options_ = options;
}

void SingularityRobustPrioritySolver::solve(const Eigen::MatrixXd& jacobian,
                                            const Eigen::VectorXd& taskRate, const TaskBlock& extra,
                                            SingularityRobustPriorityResult& result) {
  const int n = static_cast<int>(jacobian.cols());
  result.secondaryRows = 0;
  result.secondaryRank = 0;
  if (!detail::beginPrioritySolve(jacobian, taskRate, extra, result, activeJacobian_, activeRate_))
    return;

  detail::factorForResult(main_, jacobian, options_.rankTolerance, result);
  main_.apply(taskRate, options_.lambda, result.particularRate);
  result.jointRates = result.particularRate;

  const int k = static_cast<int>(activeJacobian_.rows());
  result.secondaryRows = k;
  if (k > 0) {
    secondary_.compute(activeJacobian_, options_.rankTolerance);
    result.secondaryRank = secondary_.rank();
    secondary_.apply(activeRate_, options_.lambda, secondaryRate_);
    main_.projectOntoNullSpace(secondaryRate_);  // P (J_c)_lambda z-dot
    result.jointRates += secondaryRate_;
  }
  detail::computeTaskError(jacobian, taskRate, result);

  if (options_.keepMatrices) {
    main_.inverse(options_.lambda, result.dampedInverse);
    main_.nullProjector(result.projector);
    if (k > 0)
      secondary_.inverse(options_.lambda, result.secondaryInverse);
    else
      result.secondaryInverse.resize(n, 0);
  }
}

}  // namespace redlab
