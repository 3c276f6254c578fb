#pragma once
/// \file
/// What each velocity-level method is, said once: its key, title and equations, the
/// parameters it reads (with their CLI flag, scenario field, report key, defaults, allowed
/// values and equation numbers), what else it takes from the problem (the additional tasks, a
/// secondary vector v, the joint limits) and what it reports besides q-dot. The CLI, the
/// scenario reader and writer, the solver panel and the tests ask this catalogue instead of
/// testing for a method; its matrices in the book's layout are methodMatrices()
/// (method_matrices.h). The keys are listed once, in methodCatalogue() and docs/methods.md
/// (a test compares the two).

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace redlab {

struct ResolverSettings;

/// The velocity-level methods of the chapter.
enum class Method {
  PseudoInverse,         ///< Eq. 2.15-2.17, SVD
  RowRank,               ///< Eq. 2.18
  NullSpace,             ///< Eq. 2.19-2.21 (Eq. 2.94-2.97 with lambda > 0)
  Augmented,             ///< Eq. 2.33-2.36
  DampedLeastSquares,    ///< Eq. 2.47
  ConfigurationControl,  ///< Eq. 2.59
  // Beyond chapter 2 (docs/methods.md, "Beyond chapter 2").
  TaskPriority,               ///< Nakamura, Hanafusa and Yoshikawa (1987)
  SingularityRobustPriority,  ///< Chiaverini (1997)
  WeightedLeastNorm,          ///< Chan and Dubey (1995)
  SelectivelyDamped,          ///< Buss and Kim (2005)
  SaturationInNullSpace,      ///< Flacco, De Luca and Khatib (2015)
};

/// Where the value of a method parameter is kept.
enum class ParameterField {
  Lambda,           ///< ResolverSettings::lambda (damped least squares, Eq. 2.47).
  NullSpaceLambda,  ///< ResolverSettings::nullSpaceLambda (damped inverse, Eq. 2.96).
  MainWeights,      ///< ResolverSettings::mainWeights, diag(W_e) (Eq. 2.55).
  DampingWeights,   ///< ResolverSettings::dampingWeights, diag(W_v) (Eq. 2.59).
  /// TaskBlock::weights of the additional tasks, diag(W_c) (Eq. 2.56): the tasks carry their
  /// weights, so this is not a ResolverSettings field.
  TaskWeights,
  /// The `secondary` argument of VelocityResolver::resolve(), v of Eq. 2.19: it changes with
  /// the posture (v = -k grad Phi, Eq. 2.21), so it is not a setting either.
  SecondaryVector,
  /// ResolverSettings::priorityLambda, the lambda of the task-priority methods.
  PriorityLambda,
  GammaMax,    ///< ResolverSettings::gammaMax, the rate bound of sdls.
  RateBounds,  ///< ResolverSettings::rateBounds, the symmetric q-dot bounds of sns.
};

/// How many numbers a parameter has.
enum class ParameterSize {
  Scalar,
  PerTaskCoordinate,  ///< m, one per task coordinate.
  PerJoint,           ///< n, one per joint.
  PerTaskRow,         ///< One per row of the stacked additional tasks.
};

/// The values a parameter (each entry of a list) may take.
enum class ValueBound {
  Any,          ///< Any finite number.
  NonNegative,  ///< >= 0
  Positive,     ///< > 0
};

/// ">= 0", "> 0", or "" for ValueBound::Any, for messages and tool tips.
const char* boundText(ValueBound bound);
/// True when the finite `value` satisfies `bound` (NaN and infinities never do).
bool withinBound(double value, ValueBound bound);

/// One parameter a method reads.
struct MethodParameter {
  const char* key;       ///< "lambda", "we", "wv", "wc", "v": the CLI flag without "--".
  const char* label;     ///< As the book writes it, UTF-8: "λ", "W_e".
  ParameterField field;  ///< Where the value is kept.
  ParameterSize size;    ///< How many entries.
  double defaultValue;   ///< Of every entry, as the method applies it to an empty field.
  ValueBound bound;      ///< Allowed values of every entry.
  const char* equation;  ///< The book's equation that uses it, e.g. "2.47" (or the paper).
  const char* help;      ///< One line on what it does.
  /// The member of a scenario file's "method" object that holds it ("null_space_lambda"), or
  /// "" when the file keeps it elsewhere (W_c in the tasks, v in "velocity").
  const char* fileField{""};
  /// Its name in the `rates` reports, text and JSON: "lambda", "gamma_max", "W_e".
  const char* reportKey{""};
  /// The label of its field in a form where every method's fields stand together, UTF-8:
  /// "λ (damping)", "λ (Eq. 2.96)"; the label itself where it is unambiguous.
  const char* formLabel{""};
};

/// What a method reports besides q-dot and the task error, in Resolution's fields.
enum class MethodDiagnostic {
  RateSplit,               ///< q-dot_p = J_e^+ x-dot and q-dot_N = (I - J_e^+ J_e) v (Eq. 2.19).
  AugmentedDeterminant,    ///< det(J_a) (Eq. 2.36).
  ProjectedSecondaryRank,  ///< The rank of J_c P (Nakamura 1987): below its rows, an
                           ///< algorithmic singularity.
  SecondaryRank,           ///< The rank of J_c (Chiaverini 1997).
  LimitWeights,            ///< W and dH/dq of the weighted least norm (Chan and Dubey 1995).
  DirectionBounds,         ///< gamma_i of each singular direction (Buss and Kim 2005).
  Saturation,              ///< Task scale s, saturated joints and q-dot bounds (Flacco 2015).
};

/// A method and what it reads.
struct MethodInfo {
  Method method;
  const char* key;        ///< Command-line name: pinv, rowrank, nullspace, augmented, dls, config.
  const char* title;      ///< Human title.
  const char* equations;  ///< The book's equation numbers, "Eq. 2.15-2.17", or the form used.
  std::vector<MethodParameter> parameters;  ///< In the order front ends list them.
  /// Resolves the additional tasks (J_c, z-dot^d) together with the main task; the other
  /// methods only evaluate them, to report their error.
  bool usesTasks;
  /// The additional tasks must have exactly r = n - m rows, so that J_a is square (Eq. 2.36).
  bool needsRedundancyRows;
  /// Reads a secondary vector v, e.g. the gradient of a cost (v = -k grad Phi, Eq. 2.21).
  bool usesSecondaryVector;
  /// Reads the posture and the arm's joint limits (VelocityResolver::beginStep()).
  bool usesJointLimits{false};
  /// The paper the method comes from, for the methods beyond the chapter; else empty.
  const char* reference{""};
  /// What it reports besides q-dot, in the order the reports print it.
  std::vector<MethodDiagnostic> diagnostics{};

  /// The parameter with `key`, or nullptr when the method does not read it.
  const MethodParameter* parameter(const std::string& key) const;
  /// The parameter kept in `field`, or nullptr when the method does not read it.
  const MethodParameter* parameter(ParameterField field) const;
  /// True when the method reads the parameter kept in `field`.
  bool reads(ParameterField field) const { return parameter(field) != nullptr; }
  /// True when the method reports `diagnostic`.
  bool reports(MethodDiagnostic diagnostic) const;
};

/// All methods in the chapter's order.
const std::vector<MethodInfo>& methodCatalogue();
/// Information on one method.
const MethodInfo& methodInfo(Method method);
/// The first description of the parameter kept in `field`, in catalogue order (the methods
/// that share a field share its default and bound), or nullptr when no method reads it.
const MethodParameter* catalogueParameter(ParameterField field);
/// One description per setting a method may read (the parameters with a file field, which
/// ResolverSettings keeps), in the order of ParameterField: the scenario reader's members of
/// "method" and the solver panel's fields.
const std::vector<const MethodParameter*>& settingParameters();
/// Looks a method up by its key (case-sensitive). Empty when unknown.
std::optional<Method> methodFromKey(const std::string& key);

/// Writes a scalar parameter (ParameterField::Lambda, NullSpaceLambda, PriorityLambda or
/// GammaMax) into `settings`. Throws std::invalid_argument for the other fields.
void setScalarParameter(ResolverSettings& settings, ParameterField field, double value);
/// Reads a scalar parameter (the fields setScalarParameter() takes) from `settings`.
/// Throws std::invalid_argument for the other fields.
double scalarParameter(const ResolverSettings& settings, ParameterField field);
/// The list parameter (ParameterField::MainWeights, DampingWeights or RateBounds) kept in
/// `settings`. Throws std::invalid_argument for the other fields.
Eigen::VectorXd& listParameter(ResolverSettings& settings, ParameterField field);
/// As above, read-only.
const Eigen::VectorXd& listParameter(const ResolverSettings& settings, ParameterField field);

}  // namespace redlab
