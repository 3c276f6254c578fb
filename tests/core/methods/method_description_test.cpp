// The method descriptions: every method has one, its parameters are complete and their
// defaults are what the solvers apply to an empty field, and what else each method reads.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "matrix_assertions.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/tasks/task_block.h"
#include "redlab/methods/velocity_resolver.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

const std::vector<Method> kAllMethods = {Method::PseudoInverse,
                                         Method::RowRank,
                                         Method::NullSpace,
                                         Method::Augmented,
                                         Method::DampedLeastSquares,
                                         Method::ConfigurationControl,
                                         Method::TaskPriority,
                                         Method::SingularityRobustPriority,
                                         Method::WeightedLeastNorm,
                                         Method::SelectivelyDamped,
                                         Method::SaturationInNullSpace};

// The PRR arm of Example 2.1 at the posture of Example 2.2 (a), moving along x.
struct PrrStep {
  Eigen::MatrixXd jacobian = endEffectorJacobian(prrArm(), regularPosture());
  Eigen::VectorXd taskRate = Eigen::Vector2d(0.5, 0.0);

  static Eigen::VectorXd regularPosture() { return Eigen::Vector3d(0.25, kPi / 12, kPi / 3); }
};

using checks::orientationTask;

std::set<std::string> parameterKeys(Method method) {
  std::set<std::string> keys;
  for (const MethodParameter& parameter : methodInfo(method).parameters)
    keys.insert(parameter.key);
  return keys;
}

TEST(MethodDescription, EveryMethodHasOneFoundByItsKey) {
  ASSERT_EQ(methodCatalogue().size(), kAllMethods.size());
  std::set<std::string> keys;
  for (Method method : kAllMethods) {
    const MethodInfo& info = methodInfo(method);
    SCOPED_TRACE(info.key);
    EXPECT_EQ(info.method, method);
    EXPECT_FALSE(std::string(info.title).empty());
    // The chapter's methods cite its equations; the later ones give their form and paper.
    if (std::string(info.reference).empty())
      EXPECT_EQ(std::string(info.equations).rfind("Eq. 2.", 0), 0u) << info.equations;
    else
      EXPECT_EQ(std::string(info.equations).rfind("q̇ = ", 0), 0u) << info.equations;
    EXPECT_EQ(methodFromKey(info.key), method);
    keys.insert(info.key);
  }
  EXPECT_EQ(keys.size(), kAllMethods.size());
  EXPECT_FALSE(methodFromKey("magic").has_value());
  EXPECT_FALSE(methodFromKey("PINV").has_value());
}

TEST(MethodDescription, ParametersAreCompleteAndTheirDefaultsAllowed) {
  for (const MethodInfo& info : methodCatalogue()) {
    std::set<std::string> keys;
    for (const MethodParameter& parameter : info.parameters) {
      SCOPED_TRACE(std::string(info.key) + " " + parameter.key);
      EXPECT_FALSE(std::string(parameter.key).empty());
      EXPECT_FALSE(std::string(parameter.label).empty());
      // The book's equation, or for the methods beyond the chapter the paper.
      if (std::string(info.reference).empty())
        EXPECT_EQ(std::string(parameter.equation).rfind("2.", 0), 0u) << parameter.equation;
      else
        EXPECT_NE(std::string(info.reference).find(std::string(parameter.equation).substr(0, 4)),
                  std::string::npos)
            << parameter.equation;
      EXPECT_FALSE(std::string(parameter.help).empty());
      EXPECT_TRUE(withinBound(parameter.defaultValue, parameter.bound));
      EXPECT_EQ(info.parameter(parameter.key), &parameter);
      EXPECT_EQ(info.parameter(parameter.field), &parameter);
      EXPECT_TRUE(info.reads(parameter.field));
      keys.insert(parameter.key);
    }
    EXPECT_EQ(keys.size(), info.parameters.size()) << info.key << ": keys must be unique";
    EXPECT_EQ(info.parameter("bogus"), nullptr);
  }
}

TEST(MethodDescription, EachMethodReadsWhatItsSolverReads) {
  using Keys = std::set<std::string>;
  EXPECT_EQ(parameterKeys(Method::PseudoInverse), Keys{});
  EXPECT_EQ(parameterKeys(Method::RowRank), Keys{});
  EXPECT_EQ(parameterKeys(Method::NullSpace), (Keys{"lambda", "v"}));
  EXPECT_EQ(parameterKeys(Method::Augmented), Keys{});
  EXPECT_EQ(parameterKeys(Method::DampedLeastSquares), Keys{"lambda"});
  EXPECT_EQ(parameterKeys(Method::ConfigurationControl), (Keys{"we", "wc", "wv"}));
  EXPECT_EQ(parameterKeys(Method::TaskPriority), Keys{"lambda"});
  EXPECT_EQ(parameterKeys(Method::SingularityRobustPriority), Keys{"lambda"});
  EXPECT_EQ(parameterKeys(Method::WeightedLeastNorm), Keys{});
  EXPECT_EQ(parameterKeys(Method::SelectivelyDamped), Keys{"gamma-max"});
  EXPECT_EQ(parameterKeys(Method::SaturationInNullSpace), Keys{"qdot-max"});
  // Both priority methods default to lambda = 0 (undamped), unlike dls.
  EXPECT_EQ(methodInfo(Method::TaskPriority).parameter("lambda")->defaultValue, 0.0);
  EXPECT_EQ(methodInfo(Method::SaturationInNullSpace).parameter("qdot-max")->size,
            ParameterSize::PerJoint);
  // The two lambdas share a flag but not a field: 0 means "exact" only for the null space.
  EXPECT_EQ(methodInfo(Method::DampedLeastSquares).parameter("lambda")->field,
            ParameterField::Lambda);
  EXPECT_EQ(methodInfo(Method::NullSpace).parameter("lambda")->field,
            ParameterField::NullSpaceLambda);
  const MethodInfo& config = methodInfo(Method::ConfigurationControl);
  EXPECT_EQ(config.parameter("we")->bound, ValueBound::Positive);
  EXPECT_EQ(config.parameter("wv")->bound, ValueBound::NonNegative);
  EXPECT_EQ(config.parameter("wc")->bound, ValueBound::NonNegative);
  EXPECT_EQ(config.parameter("we")->size, ParameterSize::PerTaskCoordinate);
  EXPECT_EQ(config.parameter("wv")->size, ParameterSize::PerJoint);
  EXPECT_EQ(config.parameter("wc")->size, ParameterSize::PerTaskRow);
}

TEST(MethodDescription, TasksAndSecondaryVectorsAreReadByTheRightMethods) {
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    EXPECT_EQ(info.usesTasks, info.method == Method::ConfigurationControl ||
                                  info.method == Method::Augmented ||
                                  info.method == Method::TaskPriority ||
                                  info.method == Method::SingularityRobustPriority);
    EXPECT_EQ(info.usesJointLimits, info.method == Method::WeightedLeastNorm ||
                                        info.method == Method::SaturationInNullSpace);
    EXPECT_EQ(info.needsRedundancyRows, info.method == Method::Augmented);
    EXPECT_EQ(info.usesSecondaryVector, info.method == Method::NullSpace);
    EXPECT_EQ(info.usesSecondaryVector, info.reads(ParameterField::SecondaryVector));
    EXPECT_EQ(info.reads(ParameterField::TaskWeights), info.method == Method::ConfigurationControl);
  }
}

TEST(MethodDescription, ScalarDefaultsAreThoseOfUnsetSettings) {
  const ResolverSettings unset;
  EXPECT_EQ(methodInfo(Method::DampedLeastSquares).parameter("lambda")->defaultValue, unset.lambda);
  EXPECT_EQ(methodInfo(Method::NullSpace).parameter("lambda")->defaultValue, unset.nullSpaceLambda);
  EXPECT_EQ(scalarParameter(unset, ParameterField::Lambda), unset.lambda);
  EXPECT_EQ(scalarParameter(unset, ParameterField::NullSpaceLambda), unset.nullSpaceLambda);
}

TEST(MethodDescription, ScalarParametersRoundTripThroughTheirField) {
  ResolverSettings settings;
  setScalarParameter(settings, ParameterField::Lambda, 0.25);
  setScalarParameter(settings, ParameterField::NullSpaceLambda, 0.5);
  EXPECT_EQ(settings.lambda, 0.25);
  EXPECT_EQ(settings.nullSpaceLambda, 0.5);
  EXPECT_EQ(scalarParameter(settings, ParameterField::Lambda), 0.25);
  EXPECT_EQ(scalarParameter(settings, ParameterField::NullSpaceLambda), 0.5);
  for (ParameterField list : {ParameterField::MainWeights, ParameterField::DampingWeights,
                              ParameterField::TaskWeights, ParameterField::SecondaryVector}) {
    EXPECT_THROW(setScalarParameter(settings, list, 1.0), std::invalid_argument);
    EXPECT_THROW(scalarParameter(settings, list), std::invalid_argument);
  }
}

TEST(MethodDescription, BoundsSayWhatTheyAllow) {
  EXPECT_STREQ(boundText(ValueBound::NonNegative), ">= 0");
  EXPECT_STREQ(boundText(ValueBound::Positive), "> 0");
  EXPECT_STREQ(boundText(ValueBound::Any), "");
  EXPECT_TRUE(withinBound(0.0, ValueBound::NonNegative));
  EXPECT_FALSE(withinBound(-1e-12, ValueBound::NonNegative));
  EXPECT_FALSE(withinBound(0.0, ValueBound::Positive));
  EXPECT_TRUE(withinBound(1e-12, ValueBound::Positive));
  EXPECT_TRUE(withinBound(-3.0, ValueBound::Any));
  for (ValueBound bound : {ValueBound::Any, ValueBound::NonNegative, ValueBound::Positive}) {
    EXPECT_FALSE(withinBound(std::numeric_limits<double>::quiet_NaN(), bound));
    EXPECT_FALSE(withinBound(std::numeric_limits<double>::infinity(), bound));
  }
}

// An empty field and the described default of every entry must give the same answer, or the
// panels and the CLI, which show the default, would show something the solver did not use.
TEST(MethodDescription, ConfigurationControlDefaultsAreWhatTheSolverApplies) {
  const PrrStep step;
  const MethodInfo& info = methodInfo(Method::ConfigurationControl);
  const double dampingDefault = info.parameter(ParameterField::DampingWeights)->defaultValue;
  EXPECT_EQ(dampingDefault, kDefaultDampingWeight);
  const double mainDefault = info.parameter(ParameterField::MainWeights)->defaultValue;

  for (const TaskBlock& extra : {TaskBlock{}, orientationTask()}) {
    SCOPED_TRACE(extra.rows() > 0 ? "with the orientation task" : "without a task");
    ResolverSettings empty;
    empty.method = Method::ConfigurationControl;
    ResolverSettings explicitDefaults = empty;
    explicitDefaults.mainWeights = Eigen::VectorXd::Constant(2, mainDefault);
    explicitDefaults.dampingWeights = Eigen::VectorXd::Constant(3, dampingDefault);
    const Resolution fromEmpty =
        VelocityResolver(empty).resolve(step.jacobian, step.taskRate, extra);
    const Resolution fromDefaults =
        VelocityResolver(explicitDefaults).resolve(step.jacobian, step.taskRate, extra);
    ASSERT_TRUE(fromEmpty.ok()) << fromEmpty.message;
    ASSERT_TRUE(fromDefaults.ok()) << fromDefaults.message;
    EXPECT_TRUE(samples::matricesNear(fromEmpty.jointRates, fromDefaults.jointRates, 1e-15));
    // A different damping must change the answer, or the comparison above proves nothing.
    explicitDefaults.dampingWeights *= 2.0;
    const Resolution doubled =
        VelocityResolver(explicitDefaults).resolve(step.jacobian, step.taskRate, extra);
    EXPECT_GT(samples::maxAbs(doubled.jointRates - fromEmpty.jointRates), 1e-6);
  }
}

TEST(MethodDescription, NullSpaceAndDampedLeastSquaresDefaultsAreWhatTheSolversApply) {
  const PrrStep step;
  ResolverSettings nullSpace;
  nullSpace.method = Method::NullSpace;
  const MethodInfo& nullSpaceInfo = methodInfo(Method::NullSpace);
  setScalarParameter(nullSpace, ParameterField::NullSpaceLambda,
                     nullSpaceInfo.parameter("lambda")->defaultValue);
  const Eigen::VectorXd defaultV =
      Eigen::VectorXd::Constant(3, nullSpaceInfo.parameter("v")->defaultValue);
  VelocityResolver resolver(nullSpace);
  const Resolution withoutV = resolver.resolve(step.jacobian, step.taskRate);
  const Resolution withDefaultV = resolver.resolve(step.jacobian, step.taskRate, {}, defaultV);
  EXPECT_TRUE(samples::matricesNear(withoutV.jointRates, withDefaultV.jointRates, 1e-15));

  ResolverSettings dls;
  dls.method = Method::DampedLeastSquares;
  ResolverSettings described = dls;
  setScalarParameter(described, ParameterField::Lambda,
                     methodInfo(Method::DampedLeastSquares).parameter("lambda")->defaultValue);
  EXPECT_TRUE(samples::matricesNear(
      VelocityResolver(dls).resolve(step.jacobian, step.taskRate).jointRates,
      VelocityResolver(described).resolve(step.jacobian, step.taskRate).jointRates, 0.0));
}

}  // namespace
}  // namespace redlab
