#include "redlab/kinematics/jacobian_analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/SVD>

#include "redlab/kinematics/manipulability.h"

namespace redlab {

double defaultRankTolerance(const Eigen::VectorXd& singularValues, int rows, int cols) {
  // A plain loop: the solvers call this at every step for two or three values, where
  // maxCoeff()'s dynamic-size reduction costs more than the comparisons.
  double largest = 0.0;
  for (Eigen::Index i = 0; i < singularValues.size(); ++i)
    largest = std::max(largest, singularValues[i]);
  return std::max(rows, cols) * largest * std::numeric_limits<double>::epsilon();
}

JacobianAnalysis analyzeJacobian(const Eigen::MatrixXd& jacobian, double tolerance) {
  JacobianAnalysis analysis;
  const int m = static_cast<int>(jacobian.rows());
  const int n = static_cast<int>(jacobian.cols());
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeFullU | Eigen::ComputeFullV);
  analysis.singularValues = svd.singularValues();
  analysis.u = svd.matrixU();
  analysis.v = svd.matrixV();
  analysis.tolerance =
      tolerance < 0.0 ? defaultRankTolerance(analysis.singularValues, m, n) : tolerance;
  int rank = 0;
  for (int i = 0; i < analysis.singularValues.size(); ++i)
    if (analysis.singularValues[i] > analysis.tolerance)
      ++rank;
  analysis.rank = rank;
  analysis.rangeBasis = analysis.u.leftCols(rank);
  analysis.nullSpaceBasis = analysis.v.rightCols(n - rank);
  const int k = static_cast<int>(analysis.singularValues.size());
  if (k > 0) {
    const double smallest = analysis.singularValues[k - 1];
    analysis.conditionNumber = smallest > analysis.tolerance
                                   ? analysis.singularValues[0] / smallest
                                   : std::numeric_limits<double>::infinity();
    analysis.manipulability = manipulabilityFromSingularValues(analysis.singularValues);
  }
  return analysis;
}

Eigen::MatrixXd pseudoInverseFromAnalysis(const JacobianAnalysis& analysis) {
  const int n = static_cast<int>(analysis.v.rows());
  const int m = static_cast<int>(analysis.u.rows());
  Eigen::MatrixXd inverse = Eigen::MatrixXd::Zero(n, m);
  for (int i = 0; i < analysis.rank; ++i)
    inverse += analysis.v.col(i) * analysis.u.col(i).transpose() / analysis.singularValues[i];
  return inverse;
}

SingularValueMap singularValueMap(double sigma, double lambda) {
  SingularValueMap map;
  map.exact = sigma > 0.0 ? 1.0 / sigma : std::numeric_limits<double>::infinity();
  const double denominator = sigma * sigma + lambda * lambda;
  map.damped = denominator > 0.0 ? sigma / denominator : 0.0;
  return map;
}

double dampedGainBound(double lambda) {
  return lambda > 0.0 ? 0.5 / lambda : std::numeric_limits<double>::infinity();
}

}  // namespace redlab
