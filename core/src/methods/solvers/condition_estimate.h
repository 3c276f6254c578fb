#pragma once
// Estimates of the reciprocal condition number 1 / (||A||_1 ||A^-1||_1) that work in a
// caller-owned workspace; internal to the core library.

#include <limits>

#include <Eigen/Core>

namespace redlab::detail {

/// Estimates ||A^-1||_1 from a factorisation of A by Hager's method with Higham's safeguards
/// (the estimator behind LAPACK's xLACON and Eigen's rcond()). Eigen's rcond() creates new
/// vectors on every call, which allocates for dynamic sizes; this one works in `workspace`
/// (resized to n x 4 once), so a warmed-up solver stays off the heap.
/// `solve(b, x)` must write A^-1 b into x and `solveTransposed(b, x)` A^-T b; b and x are
/// distinct columns of `workspace`.
template <typename Solve, typename SolveTransposed>
double estimateInverseL1Norm(Eigen::MatrixXd& workspace, Eigen::Index n, Solve&& solve,
                             SolveTransposed&& solveTransposed) {
  workspace.resize(n, 4);
  auto probe = workspace.col(0);
  auto image = workspace.col(1);
  auto signs = workspace.col(2);
  auto previousSigns = workspace.col(3);
  const auto ones = Eigen::VectorXd::Ones(n);
  const auto signsOfImage = [&] { signs = (image.array() < 0.0).select(-ones, ones); };

  probe.setConstant(1.0 / static_cast<double>(n));
  solve(probe, image);
  double bound = image.template lpNorm<1>();
  if (n == 1)
    return bound;
  signsOfImage();
  // Walk to the unit vector e_j the gradient points at while the bound keeps growing. A step
  // that does not grow it still ends with its own bound, as in Eigen's rcond(), so the solvers
  // report the same estimates as they did with Eigen's estimator.
  double previousBound = bound;
  Eigen::Index previousColumn = -1;
  constexpr int kMaxSteps = 4;
  for (int step = 0; step < kMaxSteps; ++step) {
    solveTransposed(signs, probe);
    Eigen::Index column = 0;
    probe.cwiseAbs().maxCoeff(&column);
    if (column == previousColumn)
      break;
    probe.setZero();
    probe[column] = 1.0;
    solve(probe, image);
    bound = image.template lpNorm<1>();
    if (bound <= previousBound)
      break;
    previousSigns = signs;
    signsOfImage();
    if (signs == previousSigns)
      break;
    previousColumn = column;
    previousBound = bound;
  }
  // Higham's alternating test vector catches matrices that fool the gradient walk.
  for (Eigen::Index i = 0; i < n; ++i)
    probe[i] = (i % 2 == 0 ? 1.0 : -1.0) * (1.0 + static_cast<double>(i) / (n - 1));
  solve(probe, image);
  const double alternative = 2.0 * image.template lpNorm<1>() / (3.0 * static_cast<double>(n));
  return alternative > bound ? alternative : bound;
}

/// 1 / (||A||_1 ||A^-1||_1) with the estimate above, with the conventions of Eigen's rcond():
/// 0 for a zero matrix and 1 for any other 1 x 1 matrix.
template <typename Solve, typename SolveTransposed>
double reciprocalCondition(Eigen::MatrixXd& workspace, double matrixL1Norm, Eigen::Index n,
                           Solve&& solve, SolveTransposed&& solveTransposed) {
  if (n == 0)
    return std::numeric_limits<double>::infinity();
  if (matrixL1Norm == 0.0)
    return 0.0;
  if (n == 1)
    return 1.0;
  const double inverseNorm = estimateInverseL1Norm(workspace, n, solve, solveTransposed);
  return inverseNorm == 0.0 ? 0.0 : (1.0 / inverseNorm) / matrixL1Norm;
}

/// ||A||_1, the largest absolute column sum, as PartialPivLU measures it.
inline double l1Norm(const Eigen::MatrixXd& matrix) {
  return matrix.cwiseAbs().colwise().sum().maxCoeff();
}

/// ||A||_1 of a symmetric A read from its lower triangle only, as LLT measures it (a product
/// J J^T may be asymmetric in the last bit, so this keeps the estimates identical).
template <typename Derived>
double lowerSymmetricL1Norm(const Eigen::MatrixBase<Derived>& matrix) {
  const Eigen::Index size = matrix.rows();
  double norm = 0.0;
  for (Eigen::Index col = 0; col < size; ++col) {
    const double sum = matrix.col(col).tail(size - col).template lpNorm<1>() +
                       matrix.row(col).head(col).template lpNorm<1>();
    if (sum > norm)
      norm = sum;
  }
  return norm;
}

}  // namespace redlab::detail
