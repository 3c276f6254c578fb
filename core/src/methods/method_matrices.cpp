#include "redlab/methods/method_matrices.h"

#include <cmath>
#include <utility>

#include <Eigen/SVD>

#include "redlab/kinematics/jacobian_analysis.h"

namespace redlab {
namespace {

// The names of one entry: UTF-8, LaTeX, ASCII.
struct Names {
  std::string text;
  std::string latex;
  std::string ascii;
};

// Builds the list in display order; every entry is added through one of these.
class MatrixList {
 public:
  void add(std::string key, const Names& names, std::string equation, Eigen::MatrixXd value,
           MatrixRole role, MatrixShape shape = MatrixShape::Matrix, std::string note = {}) {
    LabelledMatrix entry;
    entry.name = names.text;
    entry.latexName = names.latex;
    entry.equation = std::move(equation);
    entry.note = std::move(note);
    entry.value = std::move(value);
    entry.asciiName = names.ascii;
    entry.key = std::move(key);
    entry.shape = shape;
    entry.role = role;
    list_.push_back(std::move(entry));
  }

  std::vector<LabelledMatrix> take() { return std::move(list_); }

 private:
  std::vector<LabelledMatrix> list_;
};

const Names kPseudoInverse{"J_e⁺", "J_e^{+}", "J_e^+"};
const Names kDampedInverse{"J_λ⁺ = (J_eᵀJ_e + λ²I)⁻¹J_eᵀ",
                           "J_\\lambda^{+} = (J_e^T J_e + \\lambda^2 I)^{-1} J_e^T",
                           "(J_e^T J_e + lambda^2 I)^-1 J_e^T"};
const Names kProjector{"I − J_e⁺J_e", "I - J_e^{+} J_e", "I - J_e^+ J_e"};
constexpr const char* kProjectorEquation = "2.20";

// "Eq. 2.15-2.17" of the method catalogue without its "Eq. ", for the q-dot entry.
std::string methodEquations(const MethodInfo& info) {
  // The methods beyond the chapter have no equation number; their paper stands for it.
  if (info.reference[0] != '\0')
    return info.reference;
  std::string equations = info.equations;
  const std::string prefix = "Eq. ";
  if (equations.rfind(prefix, 0) == 0)
    equations.erase(0, prefix.size());
  return equations;
}

// A vector parameter as the method applied it: the settings' value, or the default of every
// entry when the field is empty (or does not fit, which the solver would have refused).
Eigen::VectorXd appliedWeights(const Eigen::VectorXd& given, Eigen::Index size,
                               const MethodParameter& parameter) {
  return given.size() == size ? given : Eigen::VectorXd::Constant(size, parameter.defaultValue);
}

// diag(W_e), diag(W_c), diag(W_v) of the methods that read them (configuration control),
// named as the catalogue names the parameters (their labels are ASCII, so one spelling serves
// the text, LaTeX and terminal names).
void addWeights(const MethodInfo& info, const ResolverSettings& settings,
                const Eigen::MatrixXd& jacobian, const TaskBlock& extra, MatrixList& list) {
  if (const MethodParameter* we = info.parameter(ParameterField::MainWeights))
    list.add(we->reportKey, {we->label, we->label, we->label}, we->equation,
             appliedWeights(settings.mainWeights, jacobian.rows(), *we), MatrixRole::Method,
             MatrixShape::Diagonal);
  if (const MethodParameter* wc = info.parameter(ParameterField::TaskWeights);
      wc && extra.rows() > 0)
    list.add(wc->reportKey, {wc->label, wc->label, wc->label}, wc->equation, extra.weights,
             MatrixRole::Method, MatrixShape::Diagonal, "0: inactive row");
  if (const MethodParameter* wv = info.parameter(ParameterField::DampingWeights))
    list.add(wv->reportKey, {wv->label, wv->label, wv->label}, wv->equation,
             appliedWeights(settings.dampingWeights, jacobian.cols(), *wv), MatrixRole::Method,
             MatrixShape::Diagonal);
}

// Sigma as the book prints it in Eq. 2.27: m x n with the singular values on its diagonal.
Eigen::MatrixXd sigmaMatrix(const Eigen::MatrixXd& jacobian, const Resolution& resolution) {
  const Eigen::VectorXd singular =
      resolution.singularValues.size() > 0
          ? resolution.singularValues
          : Eigen::JacobiSVD<Eigen::MatrixXd>(jacobian).singularValues();
  Eigen::MatrixXd sigma = Eigen::MatrixXd::Zero(jacobian.rows(), jacobian.cols());
  for (Eigen::Index i = 0; i < singular.size() && i < sigma.rows() && i < sigma.cols(); ++i)
    sigma(i, i) = singular[i];
  return sigma;
}

void addConfigurationMatrices(const Resolution& resolution, bool hasExtra, MatrixList& list) {
  const Names normal =
      hasExtra ? Names{"J_eᵀW_eJ_e + J_cᵀW_cJ_c + W_v", "J_e^T W_e J_e + J_c^T W_c J_c + W_v",
                       "J_e^T W_e J_e + J_c^T W_c J_c + W_v"}
               : Names{"J_eᵀW_eJ_e + W_v", "J_e^T W_e J_e + W_v", "J_e^T W_e J_e + W_v"};
  list.add("normal_matrix", normal, "2.59", resolution.normalMatrix, MatrixRole::Method);
  list.add("normal_inverse",
           {"(" + normal.text + ")⁻¹", "(" + normal.latex + ")^{-1}", "(" + normal.ascii + ")^-1"},
           "2.59", resolution.inverse, MatrixRole::Method);
}

// J^+ (or J_lambda), J_c P and its inverse (priority), or (J_c)_lambda (srpriority).
void addPriorityMatrices(const ResolverSettings& settings, const Resolution& resolution,
                         bool hasExtra, MatrixList& list) {
  const bool damped = settings.priorityLambda > 0.0;
  if (settings.method == Method::SingularityRobustPriority && damped)
    list.add("damped_inverse", {"J_λ", "J_\\lambda", "J_lambda"}, "Chiaverini 1997",
             resolution.inverse, MatrixRole::Method, MatrixShape::Matrix, "damped");
  else
    list.add("pseudo_inverse", kPseudoInverse, "2.16", resolution.inverse, MatrixRole::Method);
  if (!hasExtra)
    return;
  if (settings.method == Method::TaskPriority) {
    list.add("projected_task", {"J_c P", "J_c P", "J_c P"}, "Nakamura 1987",
             resolution.projectedTask, MatrixRole::Method, MatrixShape::Matrix,
             "rank " + std::to_string(resolution.secondaryRank));
    list.add("projected_inverse",
             damped ? Names{"(J_c P)_λ", "(J_c P)_\\lambda", "(J_c P)_lambda"}
                    : Names{"(J_c P)⁺", "(J_c P)^{+}", "(J_c P)^+"},
             "Nakamura 1987", resolution.projectedInverse, MatrixRole::Method, MatrixShape::Matrix,
             damped ? "damped" : "");
  } else {
    list.add("secondary_inverse",
             damped ? Names{"(J_c)_λ", "(J_c)_\\lambda", "(J_c)_lambda"}
                    : Names{"J_c⁺", "J_c^{+}", "J_c^+"},
             "Chiaverini 1997", resolution.projectedInverse, MatrixRole::Method,
             MatrixShape::Matrix, damped ? "damped" : "");
  }
}

// W (1 free, 0 saturated), the box, (J W)^+ and the task scale s of SNS.
void addSaturationMatrices(const Resolution& resolution, MatrixList& list) {
  std::string saturated;
  for (int joint : resolution.saturatedJoints)
    saturated += (saturated.empty() ? "saturated: " : ", ") + std::to_string(joint + 1);
  list.add("W", {"W", "W", "W"}, "Flacco 2015", resolution.selection, MatrixRole::Method,
           MatrixShape::Diagonal, saturated.empty() ? "no joint saturated" : saturated);
  list.add("rate_lower", {"dq/dt lo", "\\dot{q}_{lo}", "q-dot lo"}, "Flacco 2015",
           resolution.rateLower, MatrixRole::Method, MatrixShape::Vector);
  list.add("rate_upper", {"dq/dt hi", "\\dot{q}_{hi}", "q-dot hi"}, "Flacco 2015",
           resolution.rateUpper, MatrixRole::Method, MatrixShape::Vector);
  list.add("weighted_inverse", {"(J_e W)⁺", "(J_e W)^{+}", "(J_e W)^+"}, "Flacco 2015",
           resolution.inverse, MatrixRole::Method);
  list.add("task_scale", {"s", "s", "s"}, "Flacco 2015",
           Eigen::MatrixXd::Constant(1, 1, resolution.taskScale), MatrixRole::Method,
           MatrixShape::Matrix, resolution.taskScale < 1.0 ? "task slowed" : "");
}

// How much sdls damped each singular direction: |phi_i| / |(alpha_i / sigma_i) v_i| in the
// max norm, 1 where the share was within gamma_i, 0 for a direction below the rank tolerance
// (gamma_i = 0, skipped). The solver keeps only gamma_i, so the shares are formed again from
// the SVD of J_e; a share's sign, which the SVD leaves open, does not change its size.
Eigen::VectorXd directionDamping(const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                                 const Eigen::VectorXd& bounds) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jacobian, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Eigen::VectorXd& sigma = svd.singularValues();
  Eigen::VectorXd damping = Eigen::VectorXd::Zero(bounds.size());
  for (Eigen::Index i = 0; i < bounds.size() && i < sigma.size(); ++i) {
    if (!(bounds[i] > 0.0) || !(sigma[i] > 0.0))
      continue;
    const double share = (std::abs(svd.matrixU().col(i).dot(taskRate)) / sigma[i]) *
                         svd.matrixV().col(i).cwiseAbs().maxCoeff();
    damping[i] = share <= bounds[i] ? 1.0 : bounds[i] / share;
  }
  return damping;
}

// sigma_i, gamma_i and, when x-dot is known, the damping of each singular direction of sdls.
void addSelectiveDamping(const Resolution& resolution, const Eigen::MatrixXd& jacobian,
                         const Eigen::VectorXd& taskRate, MatrixList& list) {
  list.add("sigma", {"Σ", "\\Sigma", "sigma"}, "", sigmaMatrix(jacobian, resolution),
           MatrixRole::Factor);
  list.add("singular_values", {"σ_i", "\\sigma_i", "sigma_i"}, "Buss 2005",
           resolution.singularValues, MatrixRole::Method, MatrixShape::Vector, "of J_e");
  list.add("direction_bounds", {"γ_i", "\\gamma_i", "gamma_i"}, "Buss 2005",
           resolution.directionBounds, MatrixRole::Method, MatrixShape::Vector,
           "bound of each singular direction");
  if (taskRate.size() != jacobian.rows() || resolution.directionBounds.size() == 0)
    return;
  list.add("direction_damping",
           {"|φ_i| / |(u_iᵀẋ/σ_i) v_i|",
            "\\|\\phi_i\\|_\\infty / \\|(u_i^T \\dot{x} / \\sigma_i) v_i\\|_\\infty",
            "|phi_i| / |(u_i^T x-dot / sigma_i) v_i|"},
           "Buss 2005", directionDamping(jacobian, taskRate, resolution.directionBounds),
           MatrixRole::Method, MatrixShape::Vector,
           "damping of each singular direction: 1 undamped, below 1 held to γ_i, 0 skipped");
}

// The matrices the method forms, named as in the book.
void addMethodMatrices(const ResolverSettings& settings, const Resolution& resolution,
                       const Eigen::MatrixXd& jacobian, const Eigen::VectorXd& taskRate,
                       bool hasExtra, MatrixList& list) {
  const Eigen::MatrixXd& inverse = resolution.inverse;
  switch (settings.method) {
    case Method::PseudoInverse:
      list.add("u", {"U", "U", "u"}, "2.17", resolution.u, MatrixRole::Factor);
      list.add("sigma", {"Σ", "\\Sigma", "sigma"}, "2.17", sigmaMatrix(jacobian, resolution),
               MatrixRole::Factor);
      list.add("v", {"V", "V", "v"}, "2.17", resolution.v, MatrixRole::Factor);
      list.add("pseudo_inverse",
               {kPseudoInverse.text, kPseudoInverse.latex, "J_e^+ = v sigma* u^T"}, "2.16-2.17",
               inverse, MatrixRole::Method, MatrixShape::Matrix, "by the SVD");
      break;
    case Method::RowRank:
      list.add("pseudo_inverse",
               {"J_e⁺ = J_eᵀ(J_e J_eᵀ)⁻¹", "J_e^{+} = J_e^T (J_e J_e^T)^{-1}",
                "J_e^+ = J_e^T (J_e J_e^T)^-1"},
               "2.18", inverse, MatrixRole::Method, MatrixShape::Matrix,
               inverse.size() == 0 ? "J_e J_eᵀ is singular" : "");
      break;
    case Method::NullSpace:
      if (settings.nullSpaceLambda > 0.0)
        list.add("pseudo_inverse",
                 {kDampedInverse.text, kDampedInverse.latex, "J_e^+ = " + kDampedInverse.ascii},
                 "2.96", inverse, MatrixRole::Method, MatrixShape::Matrix, "damped");
      else
        list.add("pseudo_inverse", kPseudoInverse, "2.16", inverse, MatrixRole::Method);
      break;
    case Method::Augmented:
      list.add("J_a", {"J_a = [J_e; J_c]", "J_a", "J_a"}, "2.35", resolution.augmented,
               MatrixRole::Method);
      list.add("J_a_inverse", {"J_a⁻¹", "J_a^{-1}", "J_a^-1"}, "2.36", inverse, MatrixRole::Method,
               MatrixShape::Matrix, inverse.size() == 0 ? "J_a is singular" : "");
      break;
    case Method::DampedLeastSquares:
      list.add("damped_inverse", kDampedInverse, "2.47", inverse, MatrixRole::Method,
               MatrixShape::Matrix, "damped");
      break;
    case Method::ConfigurationControl:
      addConfigurationMatrices(resolution, hasExtra, list);
      break;
    case Method::TaskPriority:
    case Method::SingularityRobustPriority:
      addPriorityMatrices(settings, resolution, hasExtra, list);
      break;
    case Method::WeightedLeastNorm:
      list.add("W", {"W", "W", "W"}, "Chan 1995", resolution.jointWeights, MatrixRole::Method,
               MatrixShape::Diagonal, "1 + |∂H/∂q_i| while it grows");
      list.add("limit_gradient", {"∂H/∂q", "\\partial H / \\partial q", "dH/dq"}, "Chan 1995",
               resolution.limitGradient, MatrixRole::Method, MatrixShape::Vector);
      list.add("weighted_inverse",
               {"W⁻¹J_eᵀ(J_e W⁻¹J_eᵀ)⁻¹", "W^{-1} J_e^T (J_e W^{-1} J_e^T)^{-1}",
                "W^-1 J_e^T (J_e W^-1 J_e^T)^-1"},
               "Chan 1995", inverse, MatrixRole::Method);
      break;
    case Method::SelectivelyDamped:
      addSelectiveDamping(resolution, jacobian, taskRate, list);
      break;
    case Method::SaturationInNullSpace:
      addSaturationMatrices(resolution, list);
      break;
  }
}

// I - J^+ J: the null-space method's own projector (for the damped method the one it
// applies); beside the other methods the one of their own J^+ where they have one, else of
// the exact pseudo-inverse of Eq. 2.16.
void addProjector(const ResolverSettings& settings, const Eigen::MatrixXd& jacobian,
                  const Resolution& resolution, MatrixList& list) {
  const Eigen::Index n = jacobian.cols();
  const bool ownProjector = settings.method == Method::TaskPriority ||
                            settings.method == Method::SingularityRobustPriority;
  if (ownProjector && resolution.projector.rows() == n) {
    list.add("projector", {"P = I − J_e⁺J_e", "P = I - J_e^{+} J_e", "P = I - J_e^+ J_e"},
             kProjectorEquation, resolution.projector, MatrixRole::Method);
    return;
  }
  if (settings.method == Method::NullSpace && resolution.projector.rows() == n) {
    const bool damped = settings.nullSpaceLambda > 0.0;
    const Names names =
        damped ? Names{"I − J_λ⁺J_e", "I - J_\\lambda^{+} J_e", kProjector.ascii} : kProjector;
    list.add("projector", names, kProjectorEquation, resolution.projector, MatrixRole::Method,
             MatrixShape::Matrix, damped ? "damped" : "");
    return;
  }
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  const bool ownPseudoInverse =
      (settings.method == Method::PseudoInverse || settings.method == Method::RowRank) &&
      resolution.inverse.rows() == n && resolution.inverse.cols() == jacobian.rows();
  if (ownPseudoInverse) {
    list.add("projector", kProjector, kProjectorEquation, identity - resolution.inverse * jacobian,
             MatrixRole::Insight);
    return;
  }
  const Eigen::MatrixXd exact = pseudoInverseFromAnalysis(analyzeJacobian(jacobian));
  list.add("projector", kProjector, kProjectorEquation, identity - exact * jacobian,
           MatrixRole::Insight, MatrixShape::Matrix, "with the exact J_e⁺ of Eq. 2.16");
}

// x-dot, z-dot_d and v, as far as the step was given them.
void addGivenRates(const MethodInfo& info, const TaskBlock& extra, const StepInputs& inputs,
                   const std::string& taskEquation, MatrixList& list) {
  if (inputs.taskRate.size() > 0)
    list.add("xdot", {"ẋ", "\\dot{x}", "x-dot"}, "", inputs.taskRate, MatrixRole::Given,
             MatrixShape::Vector);
  if (extra.rows() > 0)
    list.add("zdot_d", {"ż_d", "\\dot{z}_d", "z-dot^d"}, taskEquation, extra.desiredRate,
             MatrixRole::Given, MatrixShape::Vector);
  if (const MethodParameter* v = info.parameter(ParameterField::SecondaryVector);
      v && inputs.secondary.size() > 0)
    list.add("secondary", {v->label, v->label, v->key}, v->equation, inputs.secondary,
             MatrixRole::Given, MatrixShape::Vector);
}

// q-dot = J^+ x-dot + (I - J^+ J) v; with lambda > 0 both parts use the damped inverse
// (Eq. 2.94-2.97).
void addNullSpaceParts(const ResolverSettings& settings, const Resolution& resolution,
                       MatrixList& list) {
  const bool damped = settings.nullSpaceLambda > 0.0;
  const char* equations = "2.94-2.97";
  list.add("particular_rate",
           damped ? Names{"J_λ⁺ẋ", "J_\\lambda^{+} \\dot{x}", "J_lambda^+ x-dot"}
                  : Names{"J_e⁺ẋ", "J_e^{+} \\dot{x}", "J_e^+ x-dot"},
           damped ? equations : "2.15", resolution.particularRate, MatrixRole::Rate,
           MatrixShape::Vector, "particular");
  list.add("homogeneous_rate",
           damped ? Names{"(I − J_λ⁺J_e)v", "(I - J_\\lambda^{+} J_e) v", "(I - J_lambda^+ J_e) v"}
                  : Names{"(I − J_e⁺J_e)v", "(I - J_e^{+} J_e) v", "(I - J_e^+ J_e) v"},
           damped ? equations : kProjectorEquation, resolution.homogeneousRate, MatrixRole::Rate,
           MatrixShape::Vector, "homogeneous");
}

}  // namespace

std::vector<LabelledMatrix> methodMatrices(const ResolverSettings& settings,
                                           const Resolution& resolution,
                                           const Eigen::MatrixXd& jacobian, const TaskBlock& extra,
                                           const StepInputs& inputs) {
  const MethodInfo& info = methodInfo(settings.method);
  const bool hasExtra = extra.rows() > 0;
  // Configuration control stacks the tasks as Eq. 2.56 does, the others as Eq. 2.33.
  const std::string taskEquation =
      settings.method == Method::ConfigurationControl ? "2.56" : "2.33";
  MatrixList list;
  if (inputs.posture.size() > 0)
    list.add("q", {"q", "q", "q"}, "", inputs.posture, MatrixRole::Given, MatrixShape::Vector);
  list.add("J_e", {"J_e", "J_e", "J_e"}, "2.2", jacobian, MatrixRole::Method);
  if (hasExtra)
    list.add("J_c", {"J_c", "J_c", "J_c"}, taskEquation, extra.jacobian, MatrixRole::Method,
             MatrixShape::Matrix, "stacked tasks");
  addWeights(info, settings, jacobian, extra, list);
  addMethodMatrices(settings, resolution, jacobian, inputs.taskRate, hasExtra, list);
  addProjector(settings, jacobian, resolution, list);
  addGivenRates(info, extra, inputs, taskEquation, list);
  if (settings.method == Method::NullSpace)
    addNullSpaceParts(settings, resolution, list);
  list.add("qdot", {"dq/dt", "\\dot{q}", "q-dot"}, methodEquations(info), resolution.jointRates,
           MatrixRole::Rate, MatrixShape::Vector, resolution.ok() ? "" : "method failed: zeros");
  return list.take();
}

Eigen::MatrixXd fullMatrix(const LabelledMatrix& matrix) {
  if (matrix.shape == MatrixShape::Diagonal)
    return Eigen::Map<const Eigen::VectorXd>(matrix.value.data(), matrix.value.size()).asDiagonal();
  return matrix.value;
}

const LabelledMatrix* matrixByKey(const std::vector<LabelledMatrix>& matrices,
                                  const std::string& key) {
  for (const LabelledMatrix& matrix : matrices)
    if (matrix.key == key)
      return &matrix;
  return nullptr;
}

LabelledMatrix* matrixByKey(std::vector<LabelledMatrix>& matrices, const std::string& key) {
  for (LabelledMatrix& matrix : matrices)
    if (matrix.key == key)
      return &matrix;
  return nullptr;
}

}  // namespace redlab
