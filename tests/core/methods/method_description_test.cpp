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
  // The enumerators count from 0 without gaps, so entries for 0 ... size - 1, each once, are
  // an entry for every method.
  const std::size_t count = methodCatalogue().size();
  std::set<int> values;
  std::set<std::string> keys;
  for (const MethodInfo& entry : methodCatalogue()) {
    const Method method = entry.method;
    const MethodInfo& info = methodInfo(method);
    SCOPED_TRACE(info.key);
    EXPECT_EQ(&info, &entry);
    values.insert(static_cast<int>(method));
    EXPECT_FALSE(std::string(info.title).empty());
    // The chapter's methods cite its equations; the later ones give their form and paper.
    if (std::string(info.reference).empty())
      EXPECT_EQ(std::string(info.equations).rfind("Eq. 2.", 0), 0u) << info.equations;
    else
      EXPECT_EQ(std::string(info.equations).rfind("q̇ = ", 0), 0u) << info.equations;
    EXPECT_EQ(methodFromKey(info.key), method);
    keys.insert(info.key);
  }
  EXPECT_EQ(keys.size(), count);
  ASSERT_EQ(values.size(), count);
  EXPECT_EQ(*values.begin(), 0);
  EXPECT_EQ(*values.rbegin(), static_cast<int>(count) - 1);
  EXPECT_EQ(static_cast<int>(Method::SaturationInNullSpace), static_cast<int>(count) - 1)
      << "the last enumerator has an entry";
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

// The keys of the methods for which `has` holds.
template <typename Predicate>
std::set<std::string> methodsWhere(Predicate has) {
  std::set<std::string> keys;
  for (const MethodInfo& info : methodCatalogue())
    if (has(info))
      keys.insert(info.key);
  return keys;
}

TEST(MethodDescription, TasksAndSecondaryVectorsAreReadByTheRightMethods) {
  using Keys = std::set<std::string>;
  EXPECT_EQ(methodsWhere([](const MethodInfo& info) { return info.usesTasks; }),
            (Keys{"augmented", "config", "priority", "srpriority"}));
  EXPECT_EQ(methodsWhere([](const MethodInfo& info) { return info.usesJointLimits; }),
            (Keys{"wln", "sns"}));
  EXPECT_EQ(methodsWhere([](const MethodInfo& info) { return info.needsRedundancyRows; }),
            Keys{"augmented"});
  EXPECT_EQ(methodsWhere([](const MethodInfo& info) { return info.usesSecondaryVector; }),
            Keys{"nullspace"});
  EXPECT_EQ(methodsWhere(
                [](const MethodInfo& info) { return info.reads(ParameterField::SecondaryVector); }),
            Keys{"nullspace"});
  EXPECT_EQ(
      methodsWhere([](const MethodInfo& info) { return info.reads(ParameterField::TaskWeights); }),
      Keys{"config"});
}

// The reports and the scenario files name a parameter as they always have: these spellings are
// in users' scripts and files.
TEST(MethodDescription, ParametersKeepTheirFileAndReportSpellings) {
  const auto spelled = [](Method method, const char* key) {
    const MethodParameter& parameter = *methodInfo(method).parameter(key);
    return std::string(parameter.fileField) + "|" + parameter.reportKey;
  };
  EXPECT_EQ(spelled(Method::DampedLeastSquares, "lambda"), "lambda|lambda");
  EXPECT_EQ(spelled(Method::NullSpace, "lambda"), "null_space_lambda|lambda");
  EXPECT_EQ(spelled(Method::NullSpace, "v"), "|v");
  EXPECT_EQ(spelled(Method::ConfigurationControl, "we"), "main_weights|W_e");
  EXPECT_EQ(spelled(Method::ConfigurationControl, "wc"), "|W_c");
  EXPECT_EQ(spelled(Method::ConfigurationControl, "wv"), "damping_weights|W_v");
  EXPECT_EQ(spelled(Method::TaskPriority, "lambda"), "lambda|lambda");
  EXPECT_EQ(spelled(Method::SingularityRobustPriority, "lambda"), "lambda|lambda");
  EXPECT_EQ(spelled(Method::SelectivelyDamped, "gamma-max"), "gamma_max|gamma_max");
  EXPECT_EQ(spelled(Method::SaturationInNullSpace, "qdot-max"), "qdot_max|qdot_max");
  for (const MethodInfo& info : methodCatalogue())
    for (const MethodParameter& parameter : info.parameters) {
      SCOPED_TRACE(std::string(info.key) + " " + parameter.key);
      EXPECT_FALSE(std::string(parameter.reportKey).empty());
      // Only W_c (kept by the tasks) and v (velocity.secondary) live outside "method".
      EXPECT_EQ(std::string(parameter.fileField).empty(),
                parameter.field == ParameterField::TaskWeights ||
                    parameter.field == ParameterField::SecondaryVector);
    }
}

TEST(MethodDescription, DiagnosticsAreReportedByTheMethodsThatComputeThem) {
  const auto reporters = [](MethodDiagnostic diagnostic) {
    return methodsWhere([diagnostic](const MethodInfo& info) { return info.reports(diagnostic); });
  };
  using Keys = std::set<std::string>;
  EXPECT_EQ(reporters(MethodDiagnostic::RateSplit), Keys{"nullspace"});
  EXPECT_EQ(reporters(MethodDiagnostic::AugmentedDeterminant), Keys{"augmented"});
  EXPECT_EQ(reporters(MethodDiagnostic::ProjectedSecondaryRank), Keys{"priority"});
  EXPECT_EQ(reporters(MethodDiagnostic::SecondaryRank), Keys{"srpriority"});
  EXPECT_EQ(reporters(MethodDiagnostic::LimitWeights), Keys{"wln"});
  EXPECT_EQ(reporters(MethodDiagnostic::DirectionBounds), Keys{"sdls"});
  EXPECT_EQ(reporters(MethodDiagnostic::Saturation), Keys{"sns"});
}

// The settings a method may read, once each, as the scenario reader and the solver panel list
// them: every parameter with a file field, and each field once.
TEST(MethodDescription, SettingParametersListEverySettingOnceInFieldOrder) {
  std::vector<ParameterField> fields;
  for (const MethodParameter* parameter : settingParameters()) {
    EXPECT_NE(std::string(parameter->fileField), "") << parameter->key;
    EXPECT_EQ(catalogueParameter(parameter->field), parameter) << parameter->key;
    EXPECT_FALSE(std::string(parameter->formLabel).empty()) << parameter->key;
    fields.push_back(parameter->field);
  }
  EXPECT_EQ(fields, (std::vector<ParameterField>{
                        ParameterField::Lambda, ParameterField::NullSpaceLambda,
                        ParameterField::MainWeights, ParameterField::DampingWeights,
                        ParameterField::PriorityLambda, ParameterField::GammaMax,
                        ParameterField::RateBounds}));
  ResolverSettings settings;
  listParameter(settings, ParameterField::RateBounds) = Eigen::Vector3d(1.0, 2.0, 3.0);
  EXPECT_EQ(settings.rateBounds.size(), 3);
  EXPECT_THROW(listParameter(settings, ParameterField::Lambda), std::invalid_argument);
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
