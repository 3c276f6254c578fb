// VelocityResolver and every method through it: the same answer as each solver class used
// directly, finite results at exact singular postures, invalid input and size mismatches for
// every method, settings that fail as a whole, kept matrices, and the method catalogue.

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/methods/solvers/augmented_jacobian.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/solvers/damped_least_squares.h"
#include "redlab/methods/solvers/null_space_projection.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/methods/solvers/row_rank_pseudo_inverse.h"
#include "redlab/methods/tasks/task_block.h"
#include "redlab/methods/velocity_resolver.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

using checks::augmentingRows;
using checks::dampedInverse;
using checks::describe;
using checks::failedWithZeros;
using checks::identity;
using checks::JacobianCase;
using checks::kNaN;
using checks::randomTaskBlock;
using checks::regularCases;
using checks::scaleOf;
using checks::settingsFor;
using checks::singularCases;
using samples::matricesNear;
using samples::randomVector;

/// What one solve needs; `extra` and `secondary` are used by the methods that take them.
struct Inputs {
  Eigen::MatrixXd jacobian;
  Eigen::VectorXd taskRate;
  TaskBlock extra;
  Eigen::VectorXd secondary;
};

/// Random inputs for `method`: r = n - m rows for the augmented Jacobian, a few weighted rows
/// (one inactive) for configuration control, a random v for the null-space method.
Inputs randomInputs(std::mt19937& rng, Method method, const Eigen::MatrixXd& jacobian) {
  Inputs in;
  in.jacobian = jacobian;
  const int n = static_cast<int>(jacobian.cols());
  in.taskRate = randomVector(rng, static_cast<int>(jacobian.rows()));
  if (method == Method::Augmented)
    in.extra = augmentingRows(rng, jacobian);
  if (method == Method::ConfigurationControl)
    in.extra = randomTaskBlock(rng, 3, n, true);
  if (method == Method::NullSpace)
    in.secondary = randomVector(rng, n);
  if (method == Method::TaskPriority || method == Method::SingularityRobustPriority)
    in.extra = randomTaskBlock(rng, 1, n, false);
  return in;
}

/// Solves with the class of settings.method directly, configured as the resolver documents.
VelocitySolution solveDirectly(const ResolverSettings& settings, const Inputs& in) {
  switch (settings.method) {
    case Method::PseudoInverse: {
      PseudoInverseOptions options;
      options.rankTolerance = settings.rankTolerance;
      return PseudoInverseSolver(options).solve(in.jacobian, in.taskRate);
    }
    case Method::RowRank: {
      RowRankOptions options;
      options.computeSingularValues = settings.computeSingularValues;
      return RowRankPseudoInverseSolver(options).solve(in.jacobian, in.taskRate);
    }
    case Method::NullSpace: {
      NullSpaceProjectionOptions options;
      options.lambda = settings.nullSpaceLambda;
      options.rankTolerance = settings.rankTolerance;
      const Eigen::VectorXd v =
          in.secondary.size() ? in.secondary : Eigen::VectorXd::Zero(in.jacobian.cols());
      return NullSpaceProjectionSolver(options).solve(in.jacobian, in.taskRate, v);
    }
    case Method::Augmented: {
      AugmentedJacobianOptions options;
      options.computeSingularValues = settings.computeSingularValues;
      return AugmentedJacobianSolver(options).solve(in.jacobian, in.taskRate, in.extra);
    }
    case Method::DampedLeastSquares: {
      DampedLeastSquaresOptions options;
      options.lambda = settings.lambda;
      options.computeSingularValues = settings.computeSingularValues;
      return DampedLeastSquaresSolver(options).solve(in.jacobian, in.taskRate);
    }
    case Method::ConfigurationControl: {
      ConfigurationControlOptions options;
      options.mainWeights = settings.mainWeights;
      options.dampingWeights = settings.dampingWeights;
      options.computeSingularValues = settings.computeSingularValues;
      return ConfigurationControlSolver(options).solve(in.jacobian, in.taskRate, in.extra);
    }
    case Method::TaskPriority: {
      TaskPriorityOptions options;
      options.lambda = settings.priorityLambda;
      options.rankTolerance = settings.rankTolerance;
      TaskPriorityResult result;
      TaskPrioritySolver(options).solve(in.jacobian, in.taskRate, in.extra, result);
      return result;
    }
    case Method::SingularityRobustPriority: {
      SingularityRobustPriorityOptions options;
      options.lambda = settings.priorityLambda;
      options.rankTolerance = settings.rankTolerance;
      SingularityRobustPriorityResult result;
      SingularityRobustPrioritySolver(options).solve(in.jacobian, in.taskRate, in.extra, result);
      return result;
    }
    case Method::WeightedLeastNorm: {
      // Without beginStep() the resolver has no posture, so W = I.
      WeightedLeastNormResult result;
      WeightedLeastNormSolver{}.solve(in.jacobian, in.taskRate, Eigen::VectorXd(), result);
      return result;
    }
    case Method::SelectivelyDamped: {
      SelectivelyDampedOptions options;
      options.gammaMax = settings.gammaMax;
      options.rankTolerance = settings.rankTolerance;
      SelectivelyDampedResult result;
      SelectivelyDampedSolver(options).solve(in.jacobian, in.taskRate, result);
      return result;
    }
    case Method::SaturationInNullSpace: {
      const Eigen::VectorXd bounds =
          Eigen::VectorXd::Constant(in.jacobian.cols(), kDefaultRateBound);
      SaturationInNullSpaceResult result;
      SaturationInNullSpaceSolver{}.solve(in.jacobian, in.taskRate, -bounds, bounds, result);
      return result;
    }
  }
  throw std::logic_error("unknown method");
}

Resolution solveWithResolver(const ResolverSettings& settings, const Inputs& in) {
  VelocityResolver resolver(settings);
  return resolver.resolve(in.jacobian, in.taskRate, in.extra, in.secondary);
}

/// Runs `check` on the direct result and on the resolver's, labelled by method and path.
void forBothPaths(const ResolverSettings& settings, const Inputs& in,
                  const std::function<void(const VelocitySolution&)>& check) {
  {
    SCOPED_TRACE(std::string(methodInfo(settings.method).key) + " solver class");
    check(solveDirectly(settings, in));
  }
  {
    SCOPED_TRACE(std::string(methodInfo(settings.method).key) + " through VelocityResolver");
    check(solveWithResolver(settings, in));
  }
}

TEST(VelocityResolver, GivesTheSameAnswerAsEachSolverClass) {
  std::mt19937 rng(26);
  for (const MethodInfo& info : methodCatalogue()) {
    for (const JacobianCase& sample : regularCases()) {
      SCOPED_TRACE(std::string(info.key) + ", " + describe(sample));
      const ResolverSettings settings = settingsFor(info.method);
      const Inputs in = randomInputs(rng, info.method, sample.jacobian());
      const VelocitySolution direct = solveDirectly(settings, in);
      const Resolution resolved = solveWithResolver(settings, in);
      ASSERT_TRUE(direct.ok()) << direct.message;
      EXPECT_EQ(resolved.status, direct.status);
      EXPECT_EQ(resolved.method, info.method);
      EXPECT_TRUE(matricesNear(resolved.jointRates, direct.jointRates, 0.0));
      EXPECT_TRUE(matricesNear(resolved.taskError, direct.taskError, 0.0));
      EXPECT_EQ(resolved.rank, sample.rank);
      if (in.extra.rows() > 0) {
        EXPECT_TRUE(matricesNear(resolved.extraError,
                                 in.extra.jacobian * resolved.jointRates - in.extra.desiredRate,
                                 1e-12));
      }
    }
  }
}

TEST(VelocityResolver, NullSpaceLambdaSelectsTheDampedInverse) {
  std::mt19937 rng(27);
  ResolverSettings settings = settingsFor(Method::NullSpace);
  settings.nullSpaceLambda = 0.1;
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Inputs in = randomInputs(rng, Method::NullSpace, sample.jacobian());
    const Eigen::MatrixXd inverse = dampedInverse(in.jacobian, 0.1);
    const Eigen::VectorXd expected =
        inverse * in.taskRate +
        (identity(in.jacobian.cols()) - inverse * in.jacobian) * in.secondary;
    const Resolution resolved = solveWithResolver(settings, in);
    EXPECT_TRUE(matricesNear(resolved.jointRates, expected, 1e-9 * scaleOf(expected)));
    EXPECT_TRUE(
        matricesNear(resolved.particularRate, inverse * in.taskRate, 1e-9 * scaleOf(expected)));
  }
}

TEST(VelocityResolver, ReusingOneResolverAcrossSizesGivesFreshAnswers) {
  std::mt19937 rng(28);
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    const ResolverSettings settings = settingsFor(info.method);
    VelocityResolver resolver(settings);
    Resolution out;
    for (const JacobianCase& sample : regularCases()) {
      const Inputs in = randomInputs(rng, info.method, sample.jacobian());
      resolver.resolve(in.jacobian, in.taskRate, in.extra, in.secondary, out);
      const Resolution fresh = solveWithResolver(settings, in);
      EXPECT_TRUE(matricesNear(out.jointRates, fresh.jointRates, 0.0)) << describe(sample);
    }
  }
}

TEST(EveryMethod, StaysFiniteAtExactSingularPostures) {
  std::mt19937 rng(29);
  for (const MethodInfo& info : methodCatalogue()) {
    for (const JacobianCase& sample : singularCases()) {
      SCOPED_TRACE(describe(sample));
      const ResolverSettings settings = settingsFor(info.method);
      const Inputs in = randomInputs(rng, info.method, sample.jacobian());
      const Eigen::Index n = in.jacobian.cols();
      const Eigen::Index m = in.jacobian.rows();
      forBothPaths(settings, in, [&](const VelocitySolution& result) {
        ASSERT_EQ(result.jointRates.size(), n);
        ASSERT_EQ(result.taskError.size(), m);
        EXPECT_TRUE(result.jointRates.allFinite());
        EXPECT_TRUE(result.taskError.allFinite());
        EXPECT_TRUE(result.metSingularity);
        EXPECT_EQ(result.rank, sample.rank);
        switch (info.method) {
          case Method::RowRank:
            EXPECT_TRUE(failedWithZeros(result, SolveStatus::SingularMatrix, n, m));
            break;
          case Method::Augmented:
            EXPECT_TRUE(failedWithZeros(result, SolveStatus::KinematicSingularity, n, m));
            break;
          default:
            EXPECT_TRUE(result.ok()) << result.message;
        }
      });
    }
  }
}

TEST(EveryMethod, NonFiniteInputIsInvalidInputWithZeroRates) {
  std::mt19937 rng(30);
  const std::vector<JacobianCase> regular = regularCases();
  for (const MethodInfo& info : methodCatalogue()) {
    for (const JacobianCase& sample : {regular[0], regular[9], regular[40]}) {
      SCOPED_TRACE(describe(sample));
      const Inputs clean = randomInputs(rng, info.method, sample.jacobian());
      Inputs nanJacobian = clean;
      nanJacobian.jacobian(1, 2) = kNaN;
      Inputs nanRate = clean;
      nanRate.taskRate[0] = kNaN;
      Inputs infiniteRate = clean;
      infiniteRate.taskRate[1] = -std::numeric_limits<double>::infinity();
      for (const Inputs& in : {nanJacobian, nanRate, infiniteRate})
        forBothPaths(settingsFor(info.method), in, [&](const VelocitySolution& result) {
          EXPECT_TRUE(failedWithZeros(result, SolveStatus::InvalidInput, in.jacobian.cols(),
                                      in.jacobian.rows()));
        });
    }
  }
}

TEST(EveryMethod, SizeMismatchesThrow) {
  std::mt19937 rng(31);
  const JacobianCase sample = regularCases()[5];
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    const ResolverSettings settings = settingsFor(info.method);
    const Inputs clean = randomInputs(rng, info.method, sample.jacobian());
    Inputs shortRate = clean;
    shortRate.taskRate.conservativeResize(clean.taskRate.size() - 1);
    Inputs longRate = clean;
    longRate.taskRate.conservativeResize(clean.taskRate.size() + 1);
    longRate.taskRate.tail(1).setZero();
    Inputs emptyJacobian = clean;
    emptyJacobian.jacobian.resize(0, 0);
    emptyJacobian.taskRate.resize(0);
    for (const Inputs& in : {shortRate, longRate, emptyJacobian}) {
      EXPECT_THROW(solveDirectly(settings, in), std::invalid_argument);
      EXPECT_THROW(solveWithResolver(settings, in), std::invalid_argument);
    }
    // Additional rows with the wrong number of columns are refused by the methods that use
    // them and by the resolver, which evaluates the extra error for every method.
    Inputs wideExtra = clean;
    wideExtra.extra = randomTaskBlock(rng, 2, static_cast<int>(clean.jacobian.cols()) + 1, false);
    EXPECT_THROW(solveWithResolver(settings, wideExtra), std::invalid_argument);
    if (info.method == Method::Augmented || info.method == Method::ConfigurationControl) {
      EXPECT_THROW(solveDirectly(settings, wideExtra), std::invalid_argument);
    }
    if (info.method == Method::NullSpace) {
      Inputs shortSecondary = clean;
      shortSecondary.secondary.conservativeResize(clean.secondary.size() - 1);
      EXPECT_THROW(solveDirectly(settings, shortSecondary), std::invalid_argument);
      EXPECT_THROW(solveWithResolver(settings, shortSecondary), std::invalid_argument);
    }
  }
}

TEST(VelocityResolver, RejectsBadSettingsAndKeepsTheOldOnes) {
  VelocityResolver resolver(settingsFor(Method::PseudoInverse));
  ResolverSettings bad = settingsFor(Method::DampedLeastSquares);
  bad.lambda = -0.1;
  EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
  bad = settingsFor(Method::NullSpace);
  bad.nullSpaceLambda = kNaN;
  EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
  bad = settingsFor(Method::ConfigurationControl);
  bad.dampingWeights = Eigen::Vector3d(0.1, -0.1, 0.1);
  EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
  bad.dampingWeights = Eigen::VectorXd();
  bad.mainWeights = Eigen::Vector2d(-1.0, 1.0);
  EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
  EXPECT_THROW(VelocityResolver{bad}, std::invalid_argument);
  EXPECT_EQ(resolver.settings().method, Method::PseudoInverse);
}

TEST(VelocityResolver, KeptMatricesAreEachMethodsMatrices) {
  std::mt19937 rng(34);
  for (const JacobianCase& sample : regularCases()) {
    SCOPED_TRACE(describe(sample));
    const Eigen::MatrixXd& j = sample.jacobian();
    const Eigen::Index n = j.cols();
    const Eigen::MatrixXd pinv = pseudoInverseFromAnalysis(analyzeJacobian(j));
    const double pinvScale = scaleOf(pinv);
    for (const MethodInfo& info : methodCatalogue()) {
      SCOPED_TRACE(info.key);
      ResolverSettings settings = settingsFor(info.method);
      settings.keepMatrices = true;
      const Inputs in = randomInputs(rng, info.method, j);
      const Resolution out = solveWithResolver(settings, in);
      ASSERT_TRUE(out.ok()) << out.message;
      switch (info.method) {
        case Method::PseudoInverse:
          EXPECT_TRUE(matricesNear(out.inverse, pinv, 1e-10 * pinvScale));
          EXPECT_TRUE(matricesNear(out.u.transpose() * out.u, identity(j.rows()), 1e-12));
          EXPECT_TRUE(matricesNear(out.v.transpose() * out.v, identity(n), 1e-12));
          break;
        case Method::RowRank:
          EXPECT_TRUE(matricesNear(out.inverse, pinv, 1e-9 * pinvScale));
          break;
        case Method::NullSpace:
          EXPECT_TRUE(matricesNear(out.inverse, pinv, 1e-10 * pinvScale));
          EXPECT_TRUE(matricesNear(out.projector, identity(n) - pinv * j, 1e-9));
          break;
        case Method::Augmented: {
          Eigen::MatrixXd ja(n, n);
          ja << j, in.extra.jacobian;
          EXPECT_TRUE(matricesNear(out.augmented, ja, 0.0));
          EXPECT_TRUE(matricesNear(out.inverse * ja, identity(n), 1e-9));
          break;
        }
        case Method::DampedLeastSquares: {
          const Eigen::MatrixXd expected = dampedInverse(j, settings.lambda);
          EXPECT_TRUE(matricesNear(out.inverse, expected, 1e-9 * scaleOf(expected)));
          break;
        }
        case Method::ConfigurationControl: {
          const Eigen::MatrixXd normal =
              j.transpose() * j +
              in.extra.jacobian.transpose() * in.extra.weights.asDiagonal() * in.extra.jacobian +
              0.1 * identity(n);
          EXPECT_TRUE(matricesNear(out.normalMatrix, normal, 1e-12 * scaleOf(normal)));
          EXPECT_TRUE(matricesNear(out.inverse * normal, identity(n), 1e-8));
          break;
        }
        case Method::TaskPriority:
        case Method::SingularityRobustPriority:
          EXPECT_TRUE(matricesNear(out.inverse, pinv, 1e-10 * pinvScale));
          EXPECT_TRUE(matricesNear(out.projector, identity(n) - pinv * j, 1e-9));
          break;
        case Method::WeightedLeastNorm:  // W = I without a posture
          EXPECT_TRUE(matricesNear(out.inverse, pinv, 1e-10 * pinvScale));
          break;
        case Method::SelectivelyDamped:  // forms no matrix beyond the SVD
          EXPECT_EQ(out.directionBounds.size(), std::min(j.rows(), n));
          break;
        case Method::SaturationInNullSpace:
          ASSERT_EQ(out.selection.size(), n);
          for (int joint : out.saturatedJoints)
            EXPECT_EQ(out.selection[joint], 0.0);
          break;
      }
    }
  }
}

TEST(VelocityResolver, AFailedSetSettingsLeavesEverySolverAsItWas) {
  // Each bad setting below is valid for the solvers configured before the bad one, so a
  // resolver that applied settings one solver at a time would be left half-changed.
  std::mt19937 rng(35);
  const JacobianCase sample = regularCases()[7];
  const Eigen::MatrixXd& j = sample.jacobian();
  const Eigen::VectorXd xdot = randomVector(rng, static_cast<int>(j.rows()));
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    const ResolverSettings good = settingsFor(info.method);
    const Inputs in = randomInputs(rng, info.method, j);
    VelocityResolver resolver(good);
    const Eigen::VectorXd before =
        resolver.resolve(in.jacobian, in.taskRate, in.extra, in.secondary).jointRates;

    ResolverSettings bad = good;
    bad.lambda = 0.7;                       // valid, and different
    bad.rankTolerance = 10.0 * scaleOf(j);  // valid, drops every direction
    bad.mainWeights = Eigen::VectorXd::Constant(j.rows(), 4.0);
    bad.nullSpaceLambda = 0.3;
    bad.dampingWeights = Eigen::VectorXd::Constant(j.cols(), -1.0);  // invalid
    EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);
    bad.dampingWeights = Eigen::VectorXd();
    bad.nullSpaceLambda = -1.0;  // invalid
    EXPECT_THROW(resolver.setSettings(bad), std::invalid_argument);

    EXPECT_EQ(resolver.settings().lambda, good.lambda);
    const Eigen::VectorXd after =
        resolver.resolve(in.jacobian, in.taskRate, in.extra, in.secondary).jointRates;
    EXPECT_TRUE(matricesNear(after, before, 0.0));
  }
}

TEST(MethodCatalogue, KeysRoundTrip) {
  ASSERT_EQ(methodCatalogue().size(), 11u);
  for (const MethodInfo& info : methodCatalogue()) {
    ASSERT_TRUE(methodFromKey(info.key).has_value()) << info.key;
    EXPECT_EQ(*methodFromKey(info.key), info.method);
    EXPECT_STREQ(methodInfo(info.method).key, info.key);
  }
  EXPECT_FALSE(methodFromKey("PINV").has_value());
}

}  // namespace
}  // namespace redlab
