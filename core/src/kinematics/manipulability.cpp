#include "redlab/kinematics/manipulability.h"

#include <Eigen/SVD>

namespace redlab {

double manipulability(const Eigen::MatrixXd& jacobian) {
  if (jacobian.size() == 0)
    return 0.0;
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian);
  return manipulabilityFromSingularValues(svd.singularValues());
}

double manipulabilityFromSingularValues(const Eigen::VectorXd& singularValues) {
  return singularValues.size() > 0 ? singularValues.prod() : 0.0;
}

}  // namespace redlab
