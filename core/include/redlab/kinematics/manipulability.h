#pragma once
/// \file
/// Manipulability w = sqrt(det(J J^T)) of a Jacobian: the volume of its velocity ellipsoid,
/// zero at a singularity (Sec. 2.2.1.1, the measure the self-motion plots and the SVD panel
/// show).

#include <Eigen/Core>

namespace redlab {

/// w = sqrt(det(J J^T)), computed as the product of the min(m, n) singular values of
/// `jacobian` (Eq. 2.17): the SVD stays accurate near a singularity, where det(J J^T) has
/// lost half of its digits. For m > n that product is sqrt(det(J^T J)). 0 for an empty matrix.
double manipulability(const Eigen::MatrixXd& jacobian);

/// The same from singular values already computed (e.g. JacobianAnalysis::singularValues):
/// their product, 0 when there are none.
double manipulabilityFromSingularValues(const Eigen::VectorXd& singularValues);

}  // namespace redlab
