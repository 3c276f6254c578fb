#pragma once
/// \file
/// Seeded, deterministic sample arms and postures for the property tests and the benchmarks,
/// plus the small numeric helpers (finite differences, matrix comparison) the core test
/// programs share.
///
/// Every generator takes a seed for std::mt19937, so a failing case can be reproduced from the
/// seed and the joint count printed by SCOPED_TRACE.

#include <cmath>
#include <cstdint>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/SVD>

#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/math_constants.h"
#include "redlab/methods/tasks/task_block.h"

namespace redlab::samples {

/// Range of the fixed link lengths of random arms (m).
inline constexpr double kMinLinkLength = 0.1;
inline constexpr double kMaxLinkLength = 1.0;
/// Range of random prismatic joint variables (m). With kMinLinkLength it keeps every current
/// link length l_i + q_i positive.
inline constexpr double kMinSlide = -0.05;
inline constexpr double kMaxSlide = 0.5;
/// Share of prismatic joints in randomArm().
inline constexpr double kPrismaticShare = 0.35;
/// A posture of a three-joint arm, (q1, q2, q3).
inline Eigen::VectorXd posture(double q1, double q2, double q3) {
  return Eigen::Vector3d(q1, q2, q3);
}

/// The book prints 4 decimals: a printed value is met when within half a unit of the last.
inline constexpr double kPrinted = 5e-5 + 1e-12;

/// A number drawn uniformly from [lower, upper). Built on the raw 32-bit output of std::mt19937
/// (fully specified by the standard) rather than std::uniform_real_distribution (whose algorithm
/// each library chooses), so the samples are the same with every compiler.
inline double uniform(std::mt19937& rng, double lower, double upper) {
  return lower + (upper - lower) * (static_cast<double>(rng()) / 4294967296.0);
}

/// An index drawn from 0 ... count - 1 (count small, so the modulo bias is negligible).
inline int uniformIndex(std::mt19937& rng, int count) {
  return static_cast<int>(rng() % static_cast<std::uint32_t>(count));
}

/// A vector of `size` entries drawn uniformly from [lower, upper].
inline Eigen::VectorXd randomVector(std::mt19937& rng, int size, double lower = -1.0,
                                    double upper = 1.0) {
  Eigen::VectorXd v(size);
  for (int i = 0; i < size; ++i)
    v[i] = uniform(rng, lower, upper);
  return v;
}

/// A matrix of rows x cols entries drawn uniformly from [lower, upper].
inline Eigen::MatrixXd randomMatrix(std::mt19937& rng, int rows, int cols, double lower = -1.0,
                                    double upper = 1.0) {
  Eigen::MatrixXd a(rows, cols);
  for (int j = 0; j < cols; ++j)
    for (int i = 0; i < rows; ++i)
      a(i, j) = uniform(rng, lower, upper);
  return a;
}

/// An arm with the given joint types and link lengths drawn from [0.1, 1] m.
inline ArmModel randomArmWithTypes(std::uint32_t seed, const std::vector<JointType>& types) {
  std::mt19937 rng(seed);
  ArmModel arm;
  arm.name = "random-" + std::to_string(seed);
  for (JointType type : types) {
    Joint joint;
    joint.type = type;
    joint.length = uniform(rng, kMinLinkLength, kMaxLinkLength);
    arm.joints.push_back(joint);
  }
  return arm;
}

/// A random arm of n joints mixing revolute and prismatic joints, link lengths in [0.1, 1] m.
/// For n >= 3 it has at least two revolute joints and one prismatic joint, so that both task
/// spaces have full rank at a generic posture.
inline ArmModel randomArm(std::uint32_t seed, int n) {
  std::mt19937 rng(seed ^ 0x9e3779b9u);
  std::vector<JointType> types(n, JointType::Revolute);
  for (JointType& type : types)
    if (uniform(rng, 0.0, 1.0) < kPrismaticShare)
      type = JointType::Prismatic;
  if (n >= 3) {
    auto count = [&](JointType wanted) {
      int c = 0;
      for (JointType type : types)
        c += type == wanted ? 1 : 0;
      return c;
    };
    while (count(JointType::Revolute) < 2)
      types[uniformIndex(rng, n)] = JointType::Revolute;
    // Here no prismatic joint means n >= 3 revolute ones, so one may change type.
    if (count(JointType::Prismatic) == 0)
      types[uniformIndex(rng, n)] = JointType::Prismatic;
  }
  return randomArmWithTypes(seed, types);
}

/// A random arm of n revolute joints only.
inline ArmModel randomRevoluteArm(std::uint32_t seed, int n) {
  return randomArmWithTypes(seed, std::vector<JointType>(n, JointType::Revolute));
}

/// A random arm of n joints whose first `prismaticCount` joints are prismatic and the rest
/// revolute (like the PRR arm).
inline ArmModel randomPrismaticFirstArm(std::uint32_t seed, int n, int prismaticCount) {
  std::vector<JointType> types(n, JointType::Revolute);
  for (int i = 0; i < prismaticCount && i < n; ++i)
    types[i] = JointType::Prismatic;
  return randomArmWithTypes(seed, types);
}

/// A random posture: revolute angles in [-pi, pi] rad, prismatic slides in [-0.05, 0.5] m.
inline Eigen::VectorXd randomPosture(const ArmModel& arm, std::mt19937& rng) {
  Eigen::VectorXd q(arm.dof());
  for (int i = 0; i < arm.dof(); ++i)
    q[i] = arm.joints[i].type == JointType::Revolute ? uniform(rng, -kPi, kPi)
                                                     : uniform(rng, kMinSlide, kMaxSlide);
  return q;
}

inline Eigen::VectorXd randomPosture(const ArmModel& arm, std::uint32_t seed) {
  std::mt19937 rng(seed);
  return randomPosture(arm, rng);
}

/// A stretched posture: the first revolute joint at `firstAngle`, every later revolute joint at
/// exactly 0 (so all links from the first revolute joint on are collinear), random slides.
inline Eigen::VectorXd stretchedPosture(const ArmModel& arm, std::uint32_t seed,
                                        double firstAngle) {
  Eigen::VectorXd q = randomPosture(arm, seed);
  bool first = true;
  for (int i = 0; i < arm.dof(); ++i) {
    if (arm.joints[i].type != JointType::Revolute)
      continue;
    q[i] = first ? firstAngle : 0.0;
    first = false;
  }
  return q;
}

/// Task space of sampleProblem(): the planar position, so m = 2 and the arms are redundant for
/// n > 2.
inline constexpr TaskSpace kProblemSpace = TaskSpace::Position;
inline constexpr int kProblemRows = 2;
/// Smallest sigma_min / sigma_max of J_e that sampleProblem() accepts (the augmented Jacobian
/// with lastJointsTask() may have kProblemConditionLimit / n). A well-conditioned problem keeps
/// timings free of the rank drops and failed factorisations a controller meets only rarely.
inline constexpr double kProblemConditionLimit = 0.05;

/// sigma_min / sigma_max of a matrix with at least one row (0 for a rank-deficient one).
inline double reciprocalCondition(const Eigen::MatrixXd& matrix) {
  const Eigen::VectorXd sigma = Eigen::JacobiSVD<Eigen::MatrixXd>(matrix).singularValues();
  return sigma[0] > 0.0 ? sigma[sigma.size() - 1] / sigma[0] : 0.0;
}

/// An arm at a posture with its J_e in kProblemSpace and a task rate x-dot to resolve.
struct SampleProblem {
  ArmModel arm{};
  Eigen::VectorXd q{};
  Eigen::MatrixXd jacobian{};
  Eigen::VectorXd taskRate{};
};

/// The J_c rows of "the last `rows` joints keep their rates": z = [q_{n-rows+1} ... q_n] with
/// unit weights and zero rates, so J_a = [J_e; 0 I] is regular exactly when the first n - rows
/// columns of J_e are.
inline TaskBlock lastJointsTask(int n, int rows) {
  TaskBlock block;
  block.name = "last joints";
  block.resize(rows, n);
  for (int i = 0; i < rows; ++i)
    block.jacobian(i, n - rows + i) = 1.0;
  block.weights.setOnes();
  return block;
}

/// A random arm of n >= 3 joints (randomArm()) at a random posture (randomPosture()) where both
/// J_e and the augmented Jacobian with lastJointsTask(n, n - 2) are well conditioned, so every
/// method solves a regular problem, and a task rate with entries in [-0.5, 0.5]. Arms and
/// postures are drawn from `seed` and n until both conditions hold.
inline SampleProblem sampleProblem(int n, std::uint32_t seed = 2024) {
  std::mt19937 rng(seed + static_cast<std::uint32_t>(n));
  const TaskBlock extra = lastJointsTask(n, n - kProblemRows);
  for (;;) {
    SampleProblem problem;
    problem.arm = randomArm(rng(), n);
    problem.q = randomPosture(problem.arm, rng);
    endEffectorJacobian(problem.arm, problem.q, kProblemSpace, problem.jacobian);
    Eigen::MatrixXd augmented(n, n);
    augmented << problem.jacobian, extra.jacobian;
    if (reciprocalCondition(problem.jacobian) < kProblemConditionLimit ||
        reciprocalCondition(augmented) < kProblemConditionLimit / n)
      continue;
    problem.taskRate = randomVector(rng, kProblemRows, -0.5, 0.5);
    return problem;
  }
}

/// The PRR arm of Example 2.1 at the regular posture of Example 2.2 (a),
/// q = [0.25 m, pi/12, pi/3], moving along x at 0.5 m/s.
inline SampleProblem prrProblem() {
  SampleProblem problem;
  problem.arm = prrArm();
  problem.q = Eigen::Vector3d(0.25, kPi / 12, kPi / 3);
  endEffectorJacobian(problem.arm, problem.q, kProblemSpace, problem.jacobian);
  problem.taskRate = Eigen::Vector2d(0.5, 0.0);
  return problem;
}

/// Central finite-difference Jacobian of f: R^n -> R^k at q with step h.
template <typename Function>
Eigen::MatrixXd centralDifference(Function&& f, const Eigen::VectorXd& q, double h = 1e-6) {
  const Eigen::VectorXd f0 = f(q);
  Eigen::MatrixXd jacobian(f0.size(), q.size());
  for (int j = 0; j < q.size(); ++j) {
    Eigen::VectorXd plus = q;
    Eigen::VectorXd minus = q;
    plus[j] += h;
    minus[j] -= h;
    jacobian.col(j) = (f(plus) - f(minus)) / (2.0 * h);
  }
  return jacobian;
}

/// Largest absolute entry of a matrix (0 for an empty one).
inline double maxAbs(const Eigen::MatrixXd& a) {
  return a.size() ? a.cwiseAbs().maxCoeff() : 0.0;
}

/// An arm at a posture, and the rank its end-effector Jacobian has there.
struct PostureSample {
  std::string label;
  ArmModel arm;
  Eigen::VectorXd q;
  TaskSpace space{TaskSpace::Position};
  int rank{0};

  Eigen::MatrixXd jacobian() const { return endEffectorJacobian(arm, q, space); }
};

/// Ratio sigma_min / sigma_max below which randomly drawn postures are rejected as nearly
/// singular by regularSamples().
inline constexpr double kRegularConditionLimit = 1e-3;

/// Random arms of n = 3 ... 30 joints at random postures whose Jacobian in `space` has full row
/// rank m, with sigma_min / sigma_max >= 1e-3 (nearly singular draws are replaced by the next).
inline std::vector<PostureSample> regularSamples(TaskSpace space) {
  std::vector<PostureSample> samples;
  const int m = taskDimension(space);
  for (int n = 3; n <= 30; ++n) {
    const std::uint32_t seed = 5000u + 37u * static_cast<std::uint32_t>(n);
    PostureSample sample;
    sample.label = "regular, n = " + std::to_string(n) + ", seed " + std::to_string(seed);
    sample.arm = randomArm(seed, n);
    sample.space = space;
    sample.rank = m;
    std::mt19937 rng(seed);
    for (;;) {
      sample.q = randomPosture(sample.arm, rng);
      const Eigen::VectorXd sigma =
          Eigen::JacobiSVD<Eigen::MatrixXd>(sample.jacobian()).singularValues();
      if (sigma[m - 1] >= kRegularConditionLimit * sigma[0])
        break;
    }
    samples.push_back(sample);
  }
  return samples;
}

/// Postures at which the Jacobian is exactly rank deficient, with the rank geometry predicts:
/// - the PRR arm at Example 2.2 (b), q = [0.25, pi/2, 0]: rank 1;
/// - revolute-only arms stretched straight (every revolute joint but the first at 0): all
///   columns are normal to the one line of the arm, rank 1 for the position, 2 with the
///   orientation row;
/// - arms whose prismatic joints all precede the revolute ones, stretched with the first
///   revolute joint at pi/2: the slides move along x and every revolute column is along x too
///   (the arm points along y), rank 1 for the position, 2 with the orientation;
/// - prismatic-only arms: every column is [1, 0], rank 1 in both task spaces.
inline std::vector<PostureSample> singularSamples() {
  std::vector<PostureSample> samples;
  auto add = [&](std::string label, ArmModel arm, Eigen::VectorXd q, TaskSpace space, int rank) {
    samples.push_back(PostureSample{std::move(label), std::move(arm), std::move(q), space, rank});
  };
  Eigen::VectorXd prrSingular(3);
  prrSingular << 0.25, kPi / 2, 0.0;
  add("PRR, Example 2.2 (b)", prrArm(), prrSingular, TaskSpace::Position, 1);
  for (int n : {3, 4, 6, 9, 13, 20, 30}) {
    const std::uint32_t seed = 7000u + static_cast<std::uint32_t>(n);
    const std::string size = "n = " + std::to_string(n);
    std::mt19937 rng(seed);
    const ArmModel revolute = randomRevoluteArm(seed, n);
    const Eigen::VectorXd straight = stretchedPosture(revolute, seed, uniform(rng, -kPi, kPi));
    add("stretched revolute arm, " + size, revolute, straight, TaskSpace::Position, 1);
    add("stretched revolute arm, " + size, revolute, straight, TaskSpace::PositionOrientation, 2);

    const int slides = 1 + n % 3 <= n - 2 ? 1 + n % 3 : 1;
    const ArmModel slidesFirst = randomPrismaticFirstArm(seed, n, slides);
    const Eigen::VectorXd upright = stretchedPosture(slidesFirst, seed, kPi / 2);
    add("upright slides-first arm, " + size, slidesFirst, upright, TaskSpace::Position, 1);
    add("upright slides-first arm, " + size, slidesFirst, upright, TaskSpace::PositionOrientation,
        2);

    const ArmModel prismatic =
        randomArmWithTypes(seed, std::vector<JointType>(n, JointType::Prismatic));
    const Eigen::VectorXd slid = randomPosture(prismatic, seed);
    add("prismatic-only arm, " + size, prismatic, slid, TaskSpace::Position, 1);
    add("prismatic-only arm, " + size, prismatic, slid, TaskSpace::PositionOrientation, 1);
  }
  return samples;
}

}  // namespace redlab::samples
