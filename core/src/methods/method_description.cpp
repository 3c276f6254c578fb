#include "redlab/methods/method_description.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "redlab/methods/velocity_resolver.h"

namespace redlab {
namespace {

// The weights of configuration control that the solver does not default itself: an empty
// diag(W_e) is the identity, and the CLI gives an additional task unit weights.
constexpr double kDefaultMainWeight = 1.0;
constexpr double kDefaultTaskWeight = 1.0;

std::vector<MethodInfo> buildCatalogue() {
  // The defaults of the scalar parameters are those of a ResolverSettings left as it is, so
  // that they are written down once, in the struct.
  const ResolverSettings unset;
  const MethodParameter dampingFactor{"lambda",
                                      "λ",
                                      ParameterField::Lambda,
                                      ParameterSize::Scalar,
                                      unset.lambda,
                                      ValueBound::NonNegative,
                                      "2.47",
                                      "Damping factor lambda of Eq. 2.47",
                                      "lambda",
                                      "lambda",
                                      "λ (damping)"};
  const MethodParameter nullSpaceLambda{
      "lambda",
      "λ",
      ParameterField::NullSpaceLambda,
      ParameterSize::Scalar,
      unset.nullSpaceLambda,
      ValueBound::NonNegative,
      "2.96",
      "lambda of the damped inverse in Eq. 2.96 (0: the exact pseudo-inverse of Eq. 2.19)",
      "null_space_lambda",
      "lambda",
      "λ (Eq. 2.96)"};
  const MethodParameter secondaryVector{
      "v",
      "v",
      ParameterField::SecondaryVector,
      ParameterSize::PerJoint,
      0.0,
      ValueBound::Any,
      "2.19",
      "Secondary vector v, projected into the null space of J_e; v = -k grad Phi follows a "
      "cost (Eq. 2.21)",
      "",  // a scenario gives v as velocity.secondary, or follows its cost
      "v",
      "v"};
  const MethodParameter mainWeights{"we",
                                    "W_e",
                                    ParameterField::MainWeights,
                                    ParameterSize::PerTaskCoordinate,
                                    kDefaultMainWeight,
                                    ValueBound::Positive,
                                    "2.55",
                                    "diag(W_e) of Eq. 2.59: one number > 0 per task coordinate",
                                    "main_weights",
                                    "W_e",
                                    "W_e"};
  const MethodParameter taskWeights{
      "wc",
      "W_c",
      ParameterField::TaskWeights,
      ParameterSize::PerTaskRow,
      kDefaultTaskWeight,
      ValueBound::NonNegative,
      "2.56",
      "diag(W_c) of Eq. 2.59: one number >= 0 per additional-task row; 0 makes a row inactive",
      "",  // a scenario's tasks carry their own weights
      "W_c",
      "W_c"};
  const MethodParameter dampingWeights{"wv",
                                       "W_v",
                                       ParameterField::DampingWeights,
                                       ParameterSize::PerJoint,
                                       kDefaultDampingWeight,
                                       ValueBound::NonNegative,
                                       "2.59",
                                       "diag(W_v) of Eq. 2.59: one number >= 0 per joint",
                                       "damping_weights",
                                       "W_v",
                                       "W_v"};

  const MethodParameter priorityLambda{
      "lambda",
      "λ",
      ParameterField::PriorityLambda,
      ParameterSize::Scalar,
      unset.priorityLambda,
      ValueBound::NonNegative,
      "Nakamura 1987",
      "lambda of the damped inverse (J_c P)_lambda; 0 uses (J_c P)^+ (with --extra joints use "
      "lambda > 0: J_c P = P is rank-deficient and the undamped answer depends on rounding)",
      "lambda",
      "lambda",
      "λ (priority)"};
  // srpriority's lambda is the same field, applied to both of its inverses.
  MethodParameter robustLambda = priorityLambda;
  robustLambda.equation = "Chiaverini 1997";
  robustLambda.help =
      "lambda of both damped inverses J_lambda and (J_c)_lambda; 0 uses the pseudo-inverses";
  const MethodParameter gammaMax{"gamma-max",
                                 "γ_max",
                                 ParameterField::GammaMax,
                                 ParameterSize::Scalar,
                                 unset.gammaMax,
                                 ValueBound::Positive,
                                 "Buss and Kim 2005",
                                 "Bound gamma_max on max |q-dot_j|, joint units per second",
                                 "gamma_max",
                                 "gamma_max",
                                 "γ_max"};
  const MethodParameter rateBounds{
      "qdot-max",
      "q̇_max",
      ParameterField::RateBounds,
      ParameterSize::PerJoint,
      kDefaultRateBound,
      ValueBound::Positive,
      "Flacco 2015",
      "Symmetric joint-rate bounds -qdot_max <= q-dot <= qdot_max: one number > 0 per joint",
      "qdot_max",
      "qdot_max",
      "max |dq/dt|"};

  return {
      {Method::PseudoInverse,
       "pinv",
       "Pseudo-inverse (SVD)",
       "Eq. 2.15-2.17",
       {},
       false,
       false,
       false},
      {Method::RowRank,
       "rowrank",
       "Full-row-rank pseudo-inverse",
       "Eq. 2.18",
       {},
       false,
       false,
       false},
      {Method::NullSpace,
       "nullspace",
       "Null-space projection",
       "Eq. 2.19-2.21, 2.94-2.97",
       {nullSpaceLambda, secondaryVector},
       false,
       false,
       true,
       false,
       "",
       {MethodDiagnostic::RateSplit}},
      {Method::Augmented,
       "augmented",
       "Augmented Jacobian",
       "Eq. 2.33-2.36",
       {},
       true,
       true,
       false,
       false,
       "",
       {MethodDiagnostic::AugmentedDeterminant}},
      {Method::DampedLeastSquares,
       "dls",
       "Damped least squares",
       "Eq. 2.43-2.48",
       {dampingFactor},
       false,
       false,
       false},
      {Method::ConfigurationControl,
       "config",
       "Configuration control",
       "Eq. 2.55-2.59",
       {mainWeights, taskWeights, dampingWeights},
       true,
       false,
       false},
      {Method::TaskPriority,
       "priority",
       "Task priority",
       "q̇ = J⁺ẋ + (J_c P)_λ (ż − J_c J⁺ẋ), P = I − J⁺J",
       {priorityLambda},
       true,
       false,
       false,
       false,
       "Nakamura, Hanafusa and Yoshikawa (1987)",
       {MethodDiagnostic::ProjectedSecondaryRank}},
      {Method::SingularityRobustPriority,
       "srpriority",
       "Singularity-robust task priority",
       "q̇ = J_λ ẋ + P (J_c)_λ ż, P = I − J⁺J",
       {robustLambda},
       true,
       false,
       false,
       false,
       "Chiaverini (1997)",
       {MethodDiagnostic::SecondaryRank}},
      {Method::WeightedLeastNorm,
       "wln",
       "Weighted least norm (joint limits)",
       "q̇ = W⁻¹Jᵀ(J W⁻¹ Jᵀ)⁻¹ ẋ, w_i = 1 + |∂H/∂q_i| while it grows",
       {},
       false,
       false,
       false,
       true,
       "Chan and Dubey (1995)",
       {MethodDiagnostic::LimitWeights}},
      {Method::SelectivelyDamped,
       "sdls",
       "Selectively damped least squares",
       "q̇ = clamp(Σ_i clamp((u_iᵀẋ/σ_i) v_i, γ_i), γ_max), γ_i = γ_max min(1, 1/M_i)",
       {gammaMax},
       false,
       false,
       false,
       false,
       "Buss and Kim (2005)",
       {MethodDiagnostic::DirectionBounds}},
      {Method::SaturationInNullSpace,
       "sns",
       "Saturation in the null space",
       "q̇ = q̇_N + (J W)⁺(s ẋ − J q̇_N), lo ≤ q̇ ≤ hi",
       {rateBounds},
       false,
       false,
       false,
       true,
       "Flacco, De Luca and Khatib (2015)",
       {MethodDiagnostic::Saturation}},
  };
}

}  // namespace

const char* boundText(ValueBound bound) {
  switch (bound) {
    case ValueBound::Any:
      return "";
    case ValueBound::NonNegative:
      return ">= 0";
    case ValueBound::Positive:
      return "> 0";
  }
  return "";
}

bool withinBound(double value, ValueBound bound) {
  if (!std::isfinite(value))
    return false;
  switch (bound) {
    case ValueBound::Any:
      return true;
    case ValueBound::NonNegative:
      return value >= 0.0;
    case ValueBound::Positive:
      return value > 0.0;
  }
  return false;
}

const MethodParameter* MethodInfo::parameter(const std::string& key) const {
  for (const MethodParameter& candidate : parameters)
    if (key == candidate.key)
      return &candidate;
  return nullptr;
}

bool MethodInfo::reports(MethodDiagnostic diagnostic) const {
  return std::find(diagnostics.begin(), diagnostics.end(), diagnostic) != diagnostics.end();
}

const MethodParameter* MethodInfo::parameter(ParameterField field) const {
  for (const MethodParameter& candidate : parameters)
    if (candidate.field == field)
      return &candidate;
  return nullptr;
}

const std::vector<MethodInfo>& methodCatalogue() {
  static const std::vector<MethodInfo> catalogue = buildCatalogue();
  return catalogue;
}

const MethodInfo& methodInfo(Method method) {
  for (const MethodInfo& info : methodCatalogue())
    if (info.method == method)
      return info;
  throw std::invalid_argument("unknown method");
}

const MethodParameter* catalogueParameter(ParameterField field) {
  for (const MethodInfo& info : methodCatalogue())
    if (const MethodParameter* parameter = info.parameter(field))
      return parameter;
  return nullptr;
}

const std::vector<const MethodParameter*>& settingParameters() {
  static const std::vector<const MethodParameter*> parameters = [] {
    std::vector<const MethodParameter*> found;
    for (const MethodInfo& info : methodCatalogue())
      for (const MethodParameter& parameter : info.parameters) {
        const bool known = std::any_of(found.begin(), found.end(), [&](const MethodParameter* p) {
          return p->field == parameter.field;
        });
        if (parameter.fileField[0] != '\0' && !known)
          found.push_back(&parameter);
      }
    std::stable_sort(found.begin(), found.end(),
                     [](const MethodParameter* a, const MethodParameter* b) {
                       return static_cast<int>(a->field) < static_cast<int>(b->field);
                     });
    return found;
  }();
  return parameters;
}

std::optional<Method> methodFromKey(const std::string& key) {
  for (const MethodInfo& info : methodCatalogue())
    if (key == info.key)
      return info.method;
  return std::nullopt;
}

void setScalarParameter(ResolverSettings& settings, ParameterField field, double value) {
  switch (field) {
    case ParameterField::Lambda:
      settings.lambda = value;
      return;
    case ParameterField::NullSpaceLambda:
      settings.nullSpaceLambda = value;
      return;
    case ParameterField::PriorityLambda:
      settings.priorityLambda = value;
      return;
    case ParameterField::GammaMax:
      settings.gammaMax = value;
      return;
    default:
      throw std::invalid_argument("not a scalar parameter of ResolverSettings");
  }
}

double scalarParameter(const ResolverSettings& settings, ParameterField field) {
  switch (field) {
    case ParameterField::Lambda:
      return settings.lambda;
    case ParameterField::NullSpaceLambda:
      return settings.nullSpaceLambda;
    case ParameterField::PriorityLambda:
      return settings.priorityLambda;
    case ParameterField::GammaMax:
      return settings.gammaMax;
    default:
      throw std::invalid_argument("not a scalar parameter of ResolverSettings");
  }
}

Eigen::VectorXd& listParameter(ResolverSettings& settings, ParameterField field) {
  switch (field) {
    case ParameterField::MainWeights:
      return settings.mainWeights;
    case ParameterField::DampingWeights:
      return settings.dampingWeights;
    case ParameterField::RateBounds:
      return settings.rateBounds;
    default:
      throw std::invalid_argument("not a list parameter of ResolverSettings");
  }
}

const Eigen::VectorXd& listParameter(const ResolverSettings& settings, ParameterField field) {
  return listParameter(const_cast<ResolverSettings&>(settings), field);
}

}  // namespace redlab
