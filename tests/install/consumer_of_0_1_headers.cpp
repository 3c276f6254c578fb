// Written against the 0.1 layout, where every public header sat directly under redlab/: it
// must still compile and link against the installed 0.2 core. It solves Example 2.2 (a) with
// the pseudo-inverse, so that the headers it reaches are the real ones.
//   consumer_of_0_1_headers   exit 0 when q1-dot is the book's 0.4466 m/s (Eq. 2.25)

#include <cmath>
#include <cstdio>

#include "redlab/arm_model.h"
#include "redlab/kinematics.h"
#include "redlab/solvers/pseudo_inverse.h"

int main() {
  const redlab::ArmModel arm = redlab::prrArm();
  Eigen::VectorXd q(3);
  q << 0.25, 0.2618, 1.0472;
  Eigen::VectorXd taskRate(2);
  taskRate << 0.5, 0.0;
  redlab::PseudoInverseSolver solver;
  const redlab::PseudoInverseResult result =
      solver.solve(redlab::endEffectorJacobian(arm, q, redlab::TaskSpace::Position), taskRate);
  std::printf("q1-dot = %.4f m/s\n", result.jointRates(0));
  return result.ok() && std::abs(result.jointRates(0) - 0.4466) < 5e-5 ? 0 : 1;
}
