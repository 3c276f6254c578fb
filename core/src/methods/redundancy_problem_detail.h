#pragma once
// Step 4 of the position-level algorithm for callers that already hold J_e; internal to the
// core library.

#include <Eigen/Core>

#include "redlab/methods/redundancy_problem.h"

namespace redlab::detail {

/// resolveRates() with step.jacobian already set to J_e(q): runTrajectory() builds it in the
/// same walk as x = f(q) (see kinematics_detail.h). `heldJoint` as in resolveRatesHolding()
/// (-1: none; the caller has checked it).
void resolveRatesWithJacobian(const RedundancyProblem& problem, const Environment& environment,
                              VelocityResolver& resolver, const Eigen::VectorXd& q,
                              const Eigen::VectorXd& taskRate, RateStep& step, int heldJoint = -1);

}  // namespace redlab::detail
