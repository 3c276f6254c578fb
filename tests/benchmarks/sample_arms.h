#pragma once
// Seeded random arms and postures for the benchmarks, so every run times the same numbers.

#include <random>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/arm_model.h"
#include "redlab/kinematics.h"
#include "redlab/tasks/task_block.h"

namespace redlab::bench {

// Every benchmark uses the planar position task, so m = 2 and the arms are redundant for n > 2.
constexpr TaskSpace kSpace = TaskSpace::Position;
constexpr int kTaskRows = 2;

// A well-conditioned posture keeps the timings free of singular-value special cases
// (rank drops, failed factorisations) that a real controller would only meet rarely.
constexpr double kMinReciprocalCondition = 0.05;

struct SampleProblem {
  ArmModel arm;
  Eigen::VectorXd q;
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd taskRate;
};

inline double reciprocalCondition(const Eigen::MatrixXd& matrix) {
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(matrix);
  const Eigen::VectorXd& sigma = svd.singularValues();
  return sigma[sigma.size() - 1] / sigma[0];
}

// An n-joint arm with roughly one prismatic joint in three, link lengths in [0.2, 1.0] m.
inline ArmModel randomArm(int n, std::mt19937& random) {
  std::uniform_real_distribution<double> length(0.2, 1.0);
  std::bernoulli_distribution prismatic(1.0 / 3.0);
  ArmModel arm;
  arm.name = "random";
  for (int i = 0; i < n; ++i)
    arm.joints.push_back(
        {prismatic(random) ? JointType::Prismatic : JointType::Revolute, length(random), {}});
  return arm;
}

// The J_c rows of "the last r joints keep their rates": z = [q_m ... q_{n-1}], so
// J_a = [J_e; 0 I] is regular exactly when the first m columns of J_e are.
inline TaskBlock lastJointsTask(int n, int rows) {
  TaskBlock block;
  block.name = "last joints";
  block.resize(rows, n);
  for (int i = 0; i < rows; ++i)
    block.jacobian(i, n - rows + i) = 1.0;
  block.weights.setOnes();
  return block;
}

// Draws arms and postures from a fixed seed until both J_e and the augmented Jacobian with
// lastJointsTask() are well conditioned, so every method solves a regular problem.
inline SampleProblem sampleProblem(int n, unsigned seed = 2024) {
  std::mt19937 random(seed + static_cast<unsigned>(n));
  std::uniform_real_distribution<double> angle(-1.5, 1.5);
  std::uniform_real_distribution<double> rate(-0.5, 0.5);
  const int r = n - kTaskRows;
  for (;;) {
    SampleProblem problem;
    problem.arm = randomArm(n, random);
    problem.q.resize(n);
    for (int i = 0; i < n; ++i)
      problem.q[i] = angle(random);
    endEffectorJacobian(problem.arm, problem.q, kSpace, problem.jacobian);
    Eigen::MatrixXd augmented(n, n);
    augmented << problem.jacobian, lastJointsTask(n, r).jacobian;
    if (reciprocalCondition(problem.jacobian) < kMinReciprocalCondition ||
        reciprocalCondition(augmented) < kMinReciprocalCondition / n)
      continue;
    problem.taskRate = Eigen::VectorXd::NullaryExpr(kTaskRows, [&] { return rate(random); });
    return problem;
  }
}

// The PRR arm of Example 2.1 at the regular posture of Example 2.2 (a), moving along x.
inline SampleProblem prrProblem() {
  SampleProblem problem;
  problem.arm = prrArm();
  problem.q = Eigen::Vector3d(0.25, 0.2617993877991494, 1.0471975511965976);
  endEffectorJacobian(problem.arm, problem.q, kSpace, problem.jacobian);
  problem.taskRate = Eigen::Vector2d(0.5, 0.0);
  return problem;
}

}  // namespace redlab::bench
