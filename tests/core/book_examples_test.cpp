#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "redlab/arm_model.h"
#include "redlab/jacobian_analysis.h"
#include "redlab/kinematics.h"
#include "redlab/velocity_resolver.h"
#include "redlab/tasks/additional_task.h"

using namespace redlab;

TEST(Scratch, PrintAll) {
  const ArmModel arm = prrArm();
  Eigen::IOFormat fmt(6, 0, ", ", "\n", "[", "]");
  Eigen::VectorXd qa(3), qb(3), xd(2);
  qa << 0.25, M_PI / 12, M_PI / 3;
  qb << 0.25, M_PI / 2, 0;
  xd << 0.5, 0;
  for (auto q : {qa, qb}) {
    auto J = endEffectorJacobian(arm, q);
    std::cout << "J=\n" << J.format(fmt) << "\n";
    auto an = analyzeJacobian(J);
    std::cout << "sv " << an.singularValues.transpose() << " rank " << an.rank << "\nU\n" << an.u << "\nV\n" << an.v << "\npinv\n" << pseudoInverseFromAnalysis(an) << "\n";
    for (auto m : methodCatalogue()) {
      ResolverSettings s; s.method = m.method; s.lambda = 0.1; s.keepMatrices = true; s.computeSingularValues = true;
      if (m.method == Method::ConfigurationControl) { s.mainWeights = Eigen::Vector2d(3,3); s.dampingWeights = Eigen::Vector3d(0.1,0.1,0.1); }
      VelocityResolver r(s);
      TaskBlock extra; OrientationTask(M_PI/12).evaluate(arm, q, extra);
      bool useExtra = m.method == Method::Augmented || m.method == Method::ConfigurationControl;
      auto res = r.resolve(J, xd, useExtra ? extra : TaskBlock{});
      std::cout << m.key << " status " << toString(res.status) << " qdot " << res.jointRates.transpose().format(fmt) << " err " << res.taskError.transpose().format(fmt) << " extra " << res.extraError.transpose().format(fmt) << " det " << res.determinant << "\ninv\n" << res.inverse.format(fmt) << "\n";
    }
  }
}
