#pragma once
// The problems the warm-solve and warm-resolve allocation tests solve: a regular posture of a
// seeded mixed R/P arm of n joints, and the sizes and options they are solved at.

#include <ostream>
#include <string>

#include <Eigen/Core>

#include <gtest/gtest.h>

#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/tasks/additional_task.h"
#include "redlab/methods/tasks/task_block.h"
#include "sample_arms.h"

namespace redlab::allocation {

// A regular posture of a seeded mixed R/P arm with m = 2, so every method succeeds; the
// augmented method gets r = n - 2 rows that hold the last joints (z = q_j, J_c = [0 I]).
struct Problem {
  ArmModel arm;
  Eigen::VectorXd q;
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd taskRate;
  Eigen::VectorXd secondary;
  TaskBlock orientation;
  TaskBlock lastJoints;
  TaskBlock allJoints;
};

inline Problem makeProblem(int n) {
  Problem p;
  p.arm = samples::randomArm(17, n);
  p.q = samples::randomPosture(p.arm, 23);
  endEffectorJacobian(p.arm, p.q, TaskSpace::Position, p.jacobian);
  p.taskRate = Eigen::Vector2d(0.3, -0.2);
  p.secondary = Eigen::VectorXd::LinSpaced(n, -0.5, 0.5);
  OrientationTask(0.1).evaluate(p.arm, p.q, {}, p.orientation);
  JointPositionTask().evaluate(p.arm, p.q, {}, p.allJoints);
  const int r = n - 2;
  p.lastJoints.resize(r, n);
  p.lastJoints.jacobian.rightCols(r).setIdentity();
  p.lastJoints.weights.setOnes();
  return p;
}

struct Case {
  int joints;
  bool singularValues;
};

inline void PrintTo(const Case& c, std::ostream* out) {
  *out << "n = " << c.joints << (c.singularValues ? ", with singular values" : "");
}

inline std::string caseName(const ::testing::TestParamInfo<Case>& info) {
  return "n" + std::to_string(info.param.joints) +
         (info.param.singularValues ? "_WithSingularValues" : "_Default");
}

/// The sizes and options of every warm test: n = 3 and 20, with and without singular values.
inline auto warmCases() {
  return ::testing::Values(Case{3, false}, Case{3, true}, Case{20, false}, Case{20, true});
}

}  // namespace redlab::allocation
