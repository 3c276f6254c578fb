// The matrices of a step in the book's layout (methodMatrices): for every method, on the PRR
// arm of Example 2.1 at q = (0.25, pi/12, pi/3), the labels and order the CLI and the matrix
// inspector rely on, and values that are what the book says they are (J^+ the Moore-Penrose
// inverse, I - J^+ J the null-space projector, J_a^-1 the inverse of J_a, the matrix of
// Eq. 2.59 built from the weights shown).

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "matrix_assertions.h"
#include "redlab/kinematics/arm_model.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/methods/solvers/configuration_control.h"
#include "redlab/methods/tasks/task_block.h"
#include "redlab/methods/velocity_resolver.h"
#include "sample_arms.h"
#include "solver_checks.h"

namespace redlab {
namespace {

// The book prints 4 decimals.
constexpr double kBookTolerance = 5e-5;
constexpr double kTight = 1e-12;

const Eigen::Vector3d kPosture(0.25, kPi / 12, kPi / 3);
const Eigen::Vector2d kTaskRate(0.5, 0.0);

using checks::orientationTask;

// One step of the PRR arm resolved with `settings` (matrices kept) and listed.
struct ListedStep {
  Eigen::MatrixXd jacobian;
  Resolution resolution;
  std::vector<LabelledMatrix> matrices;

  const LabelledMatrix& at(const std::string& key) const {
    const LabelledMatrix* matrix = matrixByKey(matrices, key);
    if (matrix == nullptr)
      throw std::out_of_range("no matrix " + key);
    return *matrix;
  }
  std::vector<std::string> keys() const {
    std::vector<std::string> list;
    for (const LabelledMatrix& matrix : matrices)
      list.push_back(matrix.key);
    return list;
  }
};

ListedStep listStep(ResolverSettings settings, const TaskBlock& extra = {},
                    const Eigen::VectorXd& secondary = {},
                    const Eigen::VectorXd& posture = kPosture) {
  settings.keepMatrices = true;
  settings.computeSingularValues = true;
  ListedStep step;
  step.jacobian = endEffectorJacobian(prrArm(), posture);
  VelocityResolver resolver(settings);
  resolver.resolve(step.jacobian, kTaskRate, extra, secondary, step.resolution);
  step.matrices = methodMatrices(settings, step.resolution, step.jacobian, extra,
                                 StepInputs{posture, kTaskRate, secondary});
  return step;
}

ResolverSettings methodSettings(Method method) {
  ResolverSettings settings;
  settings.method = method;
  return settings;
}

using checks::identity;

using Keys = std::vector<std::string>;

TEST(MethodMatrices, PseudoInverseIsTheMoorePenroseInverseOfExample22a) {
  const ListedStep step = listStep(methodSettings(Method::PseudoInverse));
  ASSERT_TRUE(step.resolution.ok()) << step.resolution.message;
  EXPECT_EQ(step.keys(),
            (Keys{"q", "J_e", "u", "sigma", "v", "pseudo_inverse", "projector", "xdot", "qdot"}));

  const LabelledMatrix& jacobian = step.at("J_e");
  Eigen::MatrixXd book(2, 3);
  book << 1.0, -0.6124, -0.4830, 0.0, 0.6124, 0.1294;  // Eq. 2.22
  EXPECT_TRUE(samples::matricesNear(jacobian.value, book, kBookTolerance));
  EXPECT_EQ(jacobian.role, MatrixRole::Method);

  const LabelledMatrix& inverse = step.at("pseudo_inverse");
  EXPECT_EQ(inverse.name, "J_e⁺");
  EXPECT_EQ(inverse.latexName, "J_e^{+}");
  EXPECT_EQ(inverse.asciiName, "J_e^+ = v sigma* u^T");
  EXPECT_EQ(inverse.equation, "2.16-2.17");
  EXPECT_EQ(inverse.role, MatrixRole::Method);
  // The four Penrose conditions, and for a full-row-rank J the form of Eq. 2.18.
  const Eigen::MatrixXd& j = step.jacobian;
  const Eigen::MatrixXd& p = inverse.value;
  EXPECT_TRUE(samples::matricesNear(j * p * j, j, kTight));
  EXPECT_TRUE(samples::matricesNear(p * j * p, p, kTight));
  EXPECT_TRUE(samples::matricesNear((j * p).transpose(), j * p, kTight));
  EXPECT_TRUE(samples::matricesNear((p * j).transpose(), p * j, kTight));
  const Eigen::MatrixXd rowRankForm = j.transpose() * (j * j.transpose()).inverse();
  EXPECT_TRUE(samples::matricesNear(p, rowRankForm, kTight));
  Eigen::MatrixXd printed(3, 2);
  printed << 0.8931, 0.9974, 0.0639, 1.6345, -0.3023, -0.0072;  // Eq. 2.24 with erratum E2
  EXPECT_TRUE(samples::matricesNear(p, printed, kBookTolerance));

  // The SVD factors are the factors of J_e and of J^+ (Eq. 2.17, 2.27).
  const LabelledMatrix& u = step.at("u");
  const LabelledMatrix& sigma = step.at("sigma");
  const LabelledMatrix& v = step.at("v");
  for (const LabelledMatrix* factor : {&u, &sigma, &v})
    EXPECT_EQ(factor->role, MatrixRole::Factor) << factor->key;
  EXPECT_EQ(sigma.asciiName, "sigma");
  EXPECT_EQ(sigma.value.rows(), 2);
  EXPECT_EQ(sigma.value.cols(), 3);
  EXPECT_TRUE(samples::matricesNear(u.value * sigma.value * v.value.transpose(), j, kTight));

  const LabelledMatrix& projector = step.at("projector");
  EXPECT_EQ(projector.role, MatrixRole::Insight);
  EXPECT_TRUE(samples::matricesNear(projector.value, identity(3) - p * j, kTight));

  const LabelledMatrix& rates = step.at("qdot");
  EXPECT_EQ(rates.name, "dq/dt");
  EXPECT_EQ(rates.shape, MatrixShape::Vector);
  EXPECT_EQ(rates.equation, "2.15-2.17");
  EXPECT_TRUE(
      samples::matricesNear(rates.value, Eigen::Vector3d(0.4466, 0.0319, -0.1511), kBookTolerance));
  EXPECT_EQ(step.at("q").role, MatrixRole::Given);
  EXPECT_TRUE(samples::matricesNear(step.at("xdot").value, kTaskRate, 0.0));
}

TEST(MethodMatrices, NullSpaceProjectorIsIMinusJPlusJ) {
  const Eigen::Vector3d v(1.0, 1.0, 1.0);
  const ListedStep step = listStep(methodSettings(Method::NullSpace), {}, v);
  ASSERT_TRUE(step.resolution.ok()) << step.resolution.message;
  EXPECT_EQ(step.keys(), (Keys{"q", "J_e", "pseudo_inverse", "projector", "xdot", "secondary",
                               "particular_rate", "homogeneous_rate", "qdot"}));
  const Eigen::MatrixXd& j = step.jacobian;
  const LabelledMatrix& inverse = step.at("pseudo_inverse");
  EXPECT_EQ(inverse.asciiName, "J_e^+");
  EXPECT_EQ(inverse.equation, "2.16");
  const Eigen::MatrixXd exact = j.transpose() * (j * j.transpose()).inverse();
  EXPECT_TRUE(samples::matricesNear(inverse.value, exact, kTight));

  const LabelledMatrix& projector = step.at("projector");
  EXPECT_EQ(projector.role, MatrixRole::Method);
  EXPECT_EQ(projector.name, "I − J_e⁺J_e");
  EXPECT_EQ(projector.asciiName, "I - J_e^+ J_e");
  EXPECT_EQ(projector.equation, "2.20");
  EXPECT_TRUE(samples::matricesNear(projector.value, identity(3) - inverse.value * j, kTight));
  EXPECT_LT(samples::maxAbs(j * projector.value), kTight);

  EXPECT_EQ(step.at("secondary").role, MatrixRole::Given);
  EXPECT_TRUE(samples::matricesNear(step.at("secondary").value, v, 0.0));
  const LabelledMatrix& particular = step.at("particular_rate");
  const LabelledMatrix& homogeneous = step.at("homogeneous_rate");
  EXPECT_EQ(particular.name, "J_e⁺ẋ");
  EXPECT_EQ(homogeneous.name, "(I − J_e⁺J_e)v");
  EXPECT_TRUE(samples::matricesNear(particular.value, inverse.value * kTaskRate, kTight));
  EXPECT_TRUE(samples::matricesNear(homogeneous.value, projector.value * v, kTight));
  EXPECT_TRUE(
      samples::matricesNear(step.at("qdot").value, particular.value + homogeneous.value, kTight));
}

TEST(MethodMatrices, DampedInversesAreNamedAndBuiltAsEq247And296) {
  const double lambda = 0.1;
  const Eigen::MatrixXd j = endEffectorJacobian(prrArm(), kPosture);
  const Eigen::MatrixXd damped =
      (j.transpose() * j + lambda * lambda * identity(3)).inverse() * j.transpose();

  ResolverSettings dls = methodSettings(Method::DampedLeastSquares);
  dls.lambda = lambda;
  const ListedStep dlsStep = listStep(dls);
  EXPECT_EQ(dlsStep.keys(), (Keys{"q", "J_e", "damped_inverse", "projector", "xdot", "qdot"}));
  const LabelledMatrix& dlsInverse = dlsStep.at("damped_inverse");
  EXPECT_EQ(dlsInverse.asciiName, "(J_e^T J_e + lambda^2 I)^-1 J_e^T");
  EXPECT_EQ(dlsInverse.equation, "2.47");
  EXPECT_TRUE(samples::matricesNear(dlsInverse.value, damped, 1e-12));
  // Damped least squares forms no projector: the one shown uses the exact J^+ and says so.
  EXPECT_EQ(dlsStep.at("projector").role, MatrixRole::Insight);
  EXPECT_EQ(dlsStep.at("projector").note, "with the exact J_e⁺ of Eq. 2.16");

  ResolverSettings nullSpace = methodSettings(Method::NullSpace);
  nullSpace.nullSpaceLambda = lambda;
  const ListedStep nullSpaceStep = listStep(nullSpace);
  const LabelledMatrix& inverse = nullSpaceStep.at("pseudo_inverse");
  EXPECT_EQ(inverse.asciiName, "J_e^+ = (J_e^T J_e + lambda^2 I)^-1 J_e^T");
  EXPECT_EQ(inverse.equation, "2.96");
  EXPECT_EQ(inverse.note, "damped");
  EXPECT_TRUE(samples::matricesNear(inverse.value, damped, 1e-12));
  const LabelledMatrix& projector = nullSpaceStep.at("projector");
  EXPECT_EQ(projector.name, "I − J_λ⁺J_e");
  EXPECT_TRUE(samples::matricesNear(projector.value, identity(3) - damped * j, 1e-12));
  // Without a v the null-space method is given none, and none is listed.
  EXPECT_EQ(matrixByKey(nullSpaceStep.matrices, "secondary"), nullptr);
}

TEST(MethodMatrices, AugmentedJacobianStacksTheTaskOfExample23) {
  const TaskBlock task = orientationTask();
  const ListedStep step = listStep(methodSettings(Method::Augmented), task);
  ASSERT_TRUE(step.resolution.ok()) << step.resolution.message;
  EXPECT_EQ(step.keys(),
            (Keys{"q", "J_e", "J_c", "J_a", "J_a_inverse", "projector", "xdot", "zdot_d", "qdot"}));
  const LabelledMatrix& stacked = step.at("J_c");
  EXPECT_EQ(stacked.equation, "2.33");
  EXPECT_TRUE(samples::matricesNear(stacked.value, task.jacobian, 0.0));
  Eigen::MatrixXd expected(3, 3);
  expected << step.jacobian, task.jacobian;
  const LabelledMatrix& augmented = step.at("J_a");
  EXPECT_EQ(augmented.name, "J_a = [J_e; J_c]");
  EXPECT_EQ(augmented.equation, "2.35");
  EXPECT_TRUE(samples::matricesNear(augmented.value, expected, kTight));
  const LabelledMatrix& inverse = step.at("J_a_inverse");
  EXPECT_EQ(inverse.asciiName, "J_a^-1");
  EXPECT_EQ(inverse.equation, "2.36");
  EXPECT_TRUE(inverse.note.empty());
  EXPECT_TRUE(samples::matricesNear(inverse.value * augmented.value, identity(3), 1e-12));
  // The row of J_a^-1 that Example 2.3 prints.
  EXPECT_TRUE(samples::matricesNear(inverse.value.row(1), Eigen::RowVector3d(0.0, 2.0706, -0.2679),
                                    kBookTolerance));
  EXPECT_TRUE(samples::matricesNear(step.at("zdot_d").value, task.desiredRate, 0.0));
}

TEST(MethodMatrices, ConfigurationControlShowsTheWeightsOfExample25) {
  const TaskBlock task = orientationTask();
  ResolverSettings settings = methodSettings(Method::ConfigurationControl);
  settings.mainWeights = Eigen::Vector2d(3.0, 3.0);
  settings.dampingWeights = Eigen::Vector3d::Constant(0.1);
  const ListedStep step = listStep(settings, task);
  ASSERT_TRUE(step.resolution.ok()) << step.resolution.message;
  EXPECT_EQ(step.keys(), (Keys{"q", "J_e", "J_c", "W_e", "W_c", "W_v", "normal_matrix",
                               "normal_inverse", "projector", "xdot", "zdot_d", "qdot"}));
  EXPECT_EQ(step.at("J_c").equation, "2.56");

  const LabelledMatrix& we = step.at("W_e");
  const LabelledMatrix& wc = step.at("W_c");
  const LabelledMatrix& wv = step.at("W_v");
  for (const LabelledMatrix* weights : {&we, &wc, &wv})
    EXPECT_EQ(weights->shape, MatrixShape::Diagonal) << weights->key;
  EXPECT_EQ(we.equation, "2.55");
  EXPECT_EQ(wc.equation, "2.56");
  EXPECT_EQ(wv.equation, "2.59");
  EXPECT_TRUE(samples::matricesNear(we.value, settings.mainWeights, 0.0));
  EXPECT_TRUE(samples::matricesNear(fullMatrix(we),
                                    Eigen::Matrix2d(Eigen::Vector2d(3, 3).asDiagonal()), 0.0));
  EXPECT_TRUE(samples::matricesNear(wc.value, task.weights, 0.0));
  EXPECT_TRUE(samples::matricesNear(wv.value, settings.dampingWeights, 0.0));

  const Eigen::MatrixXd& j = step.jacobian;
  const Eigen::MatrixXd normal = j.transpose() * fullMatrix(we) * j +
                                 task.jacobian.transpose() * fullMatrix(wc) * task.jacobian +
                                 fullMatrix(wv);
  const LabelledMatrix& shownNormal = step.at("normal_matrix");
  EXPECT_EQ(shownNormal.asciiName, "J_e^T W_e J_e + J_c^T W_c J_c + W_v");
  EXPECT_EQ(shownNormal.equation, "2.59");
  EXPECT_TRUE(samples::matricesNear(shownNormal.value, normal, 1e-12));
  const LabelledMatrix& shownInverse = step.at("normal_inverse");
  EXPECT_EQ(shownInverse.asciiName, "(J_e^T W_e J_e + J_c^T W_c J_c + W_v)^-1");
  EXPECT_TRUE(samples::matricesNear(shownInverse.value * normal, identity(3), 1e-12));
  // q-dot of Eq. 2.59 from the matrices shown.
  const Eigen::VectorXd rhs = j.transpose() * fullMatrix(we) * kTaskRate +
                              task.jacobian.transpose() * fullMatrix(wc) * task.desiredRate;
  EXPECT_TRUE(samples::matricesNear(step.at("qdot").value, shownInverse.value * rhs, 1e-12));
}

TEST(MethodMatrices, EmptyWeightsAreShownAsTheDefaultsTheSolverApplied) {
  const ListedStep step = listStep(methodSettings(Method::ConfigurationControl));
  ASSERT_TRUE(step.resolution.ok()) << step.resolution.message;
  EXPECT_EQ(matrixByKey(step.matrices, "W_c"), nullptr);
  EXPECT_TRUE(samples::matricesNear(step.at("W_e").value, Eigen::Vector2d::Ones(), 0.0));
  EXPECT_TRUE(samples::matricesNear(step.at("W_v").value,
                                    Eigen::Vector3d::Constant(kDefaultDampingWeight), 0.0));
  // Without a task the label of Eq. 2.59 has no J_c term.
  EXPECT_EQ(step.at("normal_matrix").asciiName, "J_e^T W_e J_e + W_v");
  // The W_v shown is the damping in the solver's own matrix.
  const Eigen::MatrixXd& j = step.jacobian;
  EXPECT_TRUE(samples::matricesNear(step.at("normal_matrix").value,
                                    j.transpose() * j + fullMatrix(step.at("W_v")), 1e-12));
}

TEST(MethodMatrices, AMatrixTheMethodCouldNotFormIsListedEmptyWithTheReason) {
  // Example 2.2 (b): J_e J_e^T is singular, so Eq. 2.18 has no J^+.
  const Eigen::Vector3d singular(0.25, kPi / 2, 0.0);
  const ListedStep step = listStep(methodSettings(Method::RowRank), {}, {}, singular);
  ASSERT_FALSE(step.resolution.ok());
  const LabelledMatrix& inverse = step.at("pseudo_inverse");
  EXPECT_EQ(inverse.value.size(), 0);
  EXPECT_EQ(inverse.note, "J_e J_eᵀ is singular");
  // The projector falls back to the exact pseudo-inverse, which exists at any rank.
  const LabelledMatrix& projector = step.at("projector");
  EXPECT_EQ(projector.role, MatrixRole::Insight);
  EXPECT_LT(samples::maxAbs(step.jacobian * projector.value), 1e-12);
  EXPECT_EQ(step.at("qdot").note, "method failed: zeros");
}

TEST(MethodMatrices, KeysAreUniqueForEveryMethod) {
  const TaskBlock task = orientationTask();
  for (const MethodInfo& info : methodCatalogue()) {
    SCOPED_TRACE(info.key);
    const ListedStep step = listStep(methodSettings(info.method), task, Eigen::Vector3d::Ones());
    std::vector<std::string> keys = step.keys();
    std::sort(keys.begin(), keys.end());
    EXPECT_EQ(std::adjacent_find(keys.begin(), keys.end()), keys.end());
    for (const LabelledMatrix& matrix : step.matrices) {
      EXPECT_FALSE(matrix.name.empty()) << matrix.key;
      EXPECT_FALSE(matrix.latexName.empty()) << matrix.key;
      EXPECT_FALSE(matrix.asciiName.empty()) << matrix.key;
    }
  }
}

}  // namespace
}  // namespace redlab
