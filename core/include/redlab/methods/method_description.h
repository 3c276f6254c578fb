#pragma once
/// \file
/// What each velocity-level method of Sec. 2.2 is, said once: its key, title and equations,
/// the parameters it reads (with their defaults, allowed values and equation numbers), and
/// what else it takes from the problem (the additional tasks, or a secondary vector v). The
/// CLI refuses the flags a method does not read and the solver panel shows only the fields it
/// reads, both from this description; its matrices in the book's layout are methodMatrices()
/// (method_matrices.h).

#include <optional>
#include <string>
#include <vector>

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

  /// The parameter with `key`, or nullptr when the method does not read it.
  const MethodParameter* parameter(const std::string& key) const;
  /// The parameter kept in `field`, or nullptr when the method does not read it.
  const MethodParameter* parameter(ParameterField field) const;
  bool reads(ParameterField field) const { return parameter(field) != nullptr; }
};

/// All methods in the chapter's order.
const std::vector<MethodInfo>& methodCatalogue();
/// Information on one method.
const MethodInfo& methodInfo(Method method);
/// Looks a method up by its key (case-sensitive). Empty when unknown.
std::optional<Method> methodFromKey(const std::string& key);

/// Writes a scalar parameter (ParameterField::Lambda, NullSpaceLambda, PriorityLambda or
/// GammaMax) into `settings`. Throws std::invalid_argument for the other fields.
void setScalarParameter(ResolverSettings& settings, ParameterField field, double value);
/// Reads a scalar parameter (the fields setScalarParameter() takes) from `settings`.
/// Throws std::invalid_argument for the other fields.
double scalarParameter(const ResolverSettings& settings, ParameterField field);

}  // namespace redlab
