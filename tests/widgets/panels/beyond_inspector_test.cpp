// The matrix inspector for the five methods beyond chapter 2, on the offscreen
// platform: each shows its own matrices (J+, P, J_c P and its inverse; W; the saturation set
// and the task scale; the damping of each singular direction), the matrices reproduce the
// q-dot shown by the method's form, and in a run that q-dot is the one the run took; live, wln
// shows the W of the frame solved. No name shown needs a combining dot.
#include <gtest/gtest.h>

#include <QLabel>
#include <QTest>

#include <Eigen/Dense>

#include <cmath>
#include <cstdint>
#include <string>

#include "document/scene_document.h"
#include "panels/matrix_inspector.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/method_description.h"
#include "redlab/methods/method_matrices.h"
#include "redlab/methods/solvers/weighted_least_norm.h"
#include "redlab/text/matrix_text.h"

namespace redlab::gui {
namespace {

constexpr int kPlanTimeoutMs = 60000;

void openPlannedScene(SceneDocument& document, const QString& name) {
  const QString problem = document.loadScenarioFile(":/scenarios/" + name + ".json");
  ASSERT_TRUE(problem.isEmpty()) << problem.toStdString();
  const QString refused = document.planTrajectory();
  ASSERT_TRUE(refused.isEmpty()) << refused.toStdString();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document.planning(); }, kPlanTimeoutMs));
  ASSERT_TRUE(document.trajectory().has_value());
  ASSERT_EQ(document.mode(), RunMode::Trajectory);
}

// The entry with `key`, failing the test when the inspector does not show it.
Eigen::MatrixXd shownMatrix(const MatrixInspector& inspector, const std::string& key) {
  const LabelledMatrix* matrix = matrixByKey(inspector.matrices(), key);
  EXPECT_NE(matrix, nullptr) << "the inspector shows no " << key;
  if (!matrix)
    return {};
  EXPECT_GT(matrix->value.size(), 0) << key << " is empty";
  return matrix->value;
}

// Every matrix listed is on screen: one title label carries its name.
void expectEveryMatrixDrawn(const MatrixInspector& inspector) {
  QString titles;
  for (const QLabel* label : inspector.findChildren<QLabel*>())
    titles += label->text() + "\n";
  for (const LabelledMatrix& matrix : inspector.matrices())
    EXPECT_TRUE(titles.contains(QString::fromStdString(shownName(matrix)).toHtmlEscaped()))
        << shownName(matrix);
}

Eigen::MatrixXd dampedInverse(const Eigen::MatrixXd& a, double lambda) {
  const Eigen::MatrixXd gram =
      a * a.transpose() + lambda * lambda * Eigen::MatrixXd::Identity(a.rows(), a.rows());
  return a.transpose() * gram.inverse();
}

Eigen::MatrixXd exactPseudoInverse(const Eigen::MatrixXd& a) {
  return a.completeOrthogonalDecomposition().pseudoInverse();
}

bool near(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double tolerance = 1e-9) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a - b).cwiseAbs().maxCoeff() <= tolerance * (1.0 + b.cwiseAbs().maxCoeff());
}

// The q-dot the run recorded at the cursor.
Eigen::VectorXd runRates(const SceneDocument& document) {
  return document.trajectory()->history.jointRates().col(document.cursor());
}

// What every method shows: J_e, x-dot and q-dot, after moving the cursor to `cursor`.
struct ShownStep {
  Eigen::MatrixXd j;
  Eigen::VectorXd xdot, qdot;
};

ShownStep showCursor(SceneDocument& document, MatrixInspector& inspector, int cursor) {
  document.setCursor(cursor);
  inspector.refreshNow();
  return {shownMatrix(inspector, "J_e"), shownMatrix(inspector, "xdot"),
          shownMatrix(inspector, "qdot")};
}

// What both priority methods show besides: the second task, its rate and P.
struct PriorityStep : ShownStep {
  Eigen::MatrixXd jc, p, identity;
  Eigen::VectorXd zdot;
};

PriorityStep priorityStep(SceneDocument& document, MatrixInspector& inspector, int cursor) {
  PriorityStep step;
  static_cast<ShownStep&>(step) = showCursor(document, inspector, cursor);
  step.jc = shownMatrix(inspector, "J_c");
  step.p = shownMatrix(inspector, "projector");
  step.zdot = shownMatrix(inspector, "zdot_d");
  step.identity = Eigen::MatrixXd::Identity(step.j.cols(), step.j.cols());
  expectEveryMatrixDrawn(inspector);
  return step;
}

TEST(BeyondInspector, PriorityShowsPseudoInverseProjectorProjectedTaskAndItsInverse) {
  SceneDocument document;
  openPlannedScene(document, "compare-task-priority");
  ASSERT_EQ(document.settings().method, Method::TaskPriority);
  const double lambda = document.settings().priorityLambda;
  ASSERT_GT(lambda, 0.0);
  MatrixInspector inspector(document);
  const PriorityStep s = priorityStep(document, inspector, 100);
  const Eigen::MatrixXd jPlus = shownMatrix(inspector, "pseudo_inverse");
  const Eigen::MatrixXd jcp = shownMatrix(inspector, "projected_task");
  const Eigen::MatrixXd jcpInverse = shownMatrix(inspector, "projected_inverse");
  ASSERT_FALSE(HasFailure());
  EXPECT_TRUE(near(jPlus, exactPseudoInverse(s.j)));
  EXPECT_TRUE(near(s.p, s.identity - jPlus * s.j));
  EXPECT_TRUE(near(jcp, s.jc * s.p));
  EXPECT_TRUE(near(jcpInverse, dampedInverse(jcp, lambda)));
  // Nakamura's form from the matrices shown gives the q-dot shown, which is the run's.
  EXPECT_TRUE(near(s.qdot, jPlus * s.xdot + jcpInverse * (s.zdot - s.jc * jPlus * s.xdot)));
  EXPECT_TRUE(near(s.qdot, runRates(document)));
}

TEST(BeyondInspector, SingularityRobustPriorityShowsBothDampedInversesAndTheProjector) {
  SceneDocument document;
  openPlannedScene(document, "compare-task-priority");
  ResolverSettings settings = document.settings();
  settings.method = Method::SingularityRobustPriority;
  settings.priorityLambda = 0.1;
  ASSERT_TRUE(document.setSettings(settings).isEmpty());
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  ASSERT_TRUE(QTest::qWaitFor([&] { return !document.planning(); }, kPlanTimeoutMs));
  ASSERT_TRUE(document.trajectory().has_value());
  ASSERT_EQ(document.settings().method, Method::SingularityRobustPriority);
  MatrixInspector inspector(document);
  const PriorityStep s = priorityStep(document, inspector, 300);
  const Eigen::MatrixXd jLambda = shownMatrix(inspector, "damped_inverse");
  const Eigen::MatrixXd jcLambda = shownMatrix(inspector, "secondary_inverse");
  ASSERT_FALSE(HasFailure());
  EXPECT_TRUE(near(jLambda, dampedInverse(s.j, 0.1)));
  EXPECT_TRUE(near(jcLambda, dampedInverse(s.jc, 0.1)));
  EXPECT_TRUE(near(s.p, s.identity - exactPseudoInverse(s.j) * s.j)) << "P is not damped";
  // Chiaverini's form from the matrices shown gives the q-dot shown, which is the run's.
  EXPECT_TRUE(near(s.qdot, jLambda * s.xdot + s.p * jcLambda * s.zdot));
  EXPECT_TRUE(near(s.qdot, runRates(document)));
}

TEST(BeyondInspector, WeightedLeastNormShowsTheRunsWeights) {
  SceneDocument document;
  openPlannedScene(document, "compare-wln-joint-limits");
  ASSERT_EQ(document.settings().method, Method::WeightedLeastNorm);
  const TrajectoryResult& run = *document.trajectory();
  MatrixInspector inspector(document);
  int weighted = 0;
  for (int k = 1; k + 1 < run.size(); k += 50) {
    SCOPED_TRACE("cursor " + std::to_string(k));
    const auto [j, xdot, qdot] = showCursor(document, inspector, k);
    const Eigen::VectorXd w = shownMatrix(inspector, "W");
    const Eigen::VectorXd gradient = shownMatrix(inspector, "limit_gradient");
    const Eigen::MatrixXd weightedInverse = shownMatrix(inspector, "weighted_inverse");
    ASSERT_FALSE(HasFailure());
    ASSERT_EQ(w.size(), 3);
    // Only q2 has both limits; w_i is 1 or 1 + |dH/dq_i|.
    EXPECT_EQ(w[0], 1.0);
    EXPECT_EQ(w[2], 1.0);
    EXPECT_TRUE(w[1] == 1.0 || std::abs(w[1] - (1.0 + std::abs(gradient[1]))) < 1e-12) << w[1];
    weighted += w[1] > 1.0 ? 1 : 0;
    const Eigen::MatrixXd wInverse = w.cwiseInverse().asDiagonal();
    const Eigen::MatrixXd form =
        wInverse * j.transpose() * (j * wInverse * j.transpose()).inverse();
    EXPECT_TRUE(near(weightedInverse, form));
    EXPECT_TRUE(near(qdot, form * xdot));
    // The weights are those of the run's step k (its gradient compared with step k - 1's).
    EXPECT_TRUE(near(qdot, runRates(document)));
  }
  EXPECT_GT(weighted, 0) << "the scene is meant to weight q2 near its limit";
  expectEveryMatrixDrawn(inspector);
}

TEST(BeyondInspector, WeightedLeastNormLiveShowsTheWeightsOfTheFrameSolved) {
  SceneDocument document;
  const QString problem = document.loadScenarioFile(":/scenarios/compare-wln-joint-limits.json");
  ASSERT_TRUE(problem.isEmpty()) << problem.toStdString();
  ASSERT_EQ(document.settings().method, Method::WeightedLeastNorm);
  const QString live = document.setMode(RunMode::Live);
  ASSERT_TRUE(live.isEmpty()) << live.toStdString();
  // q2 (limits -0.5 ... 0.1 rad) starts near its upper limit and is sent toward the middle,
  // so |dH/dq2| falls from frame to frame: the frames weight it 1, while W made afresh at the
  // posture, with no previous gradient, weights it 1 + |dH/dq2| > 1.
  const ArmModel& model = document.model();
  Eigen::VectorXd start(3), goal(3);
  start << 0.0, 0.08, 0.0;
  goal << 0.0, -0.3, 0.3;
  const QString placed = document.setPosture(start);
  ASSERT_TRUE(placed.isEmpty()) << placed.toStdString();
  const QString aimed =
      document.setTarget(forwardKinematics(model, goal, TaskSpace::Position).head<2>());
  ASSERT_TRUE(aimed.isEmpty()) << aimed.toStdString();
  MatrixInspector inspector(document);
  int differing = 0;
  for (int frame = 1; frame <= 30; ++frame) {
    SCOPED_TRACE("frame " + std::to_string(frame));
    document.step();
    const Resolution& solved = document.lastStep().rates.resolution;
    ASSERT_TRUE(document.lastStep().ok()) << document.lastStep().message;
    ASSERT_EQ(solved.jointWeights.size(), 3);
    inspector.refreshNow();
    const Eigen::VectorXd w = shownMatrix(inspector, "W");
    const Eigen::VectorXd gradient = shownMatrix(inspector, "limit_gradient");
    ASSERT_FALSE(HasFailure());
    EXPECT_EQ(w, solved.jointWeights);
    EXPECT_EQ(gradient, solved.limitGradient);
    JointLimitWeights fresh;
    computeJointLimitWeights(model, document.posture(), nullptr, fresh);
    ASSERT_TRUE(fresh.ok()) << fresh.message;
    if (solved.jointWeights[1] == 1.0 && fresh.weights[1] > 1.0)
      ++differing;
  }
  EXPECT_GT(differing, 0) << "q2 is meant to move away from its limit";
  expectEveryMatrixDrawn(inspector);
}

TEST(BeyondInspector, SnsShowsTheSaturationSetAndTheTaskScaleOfTheRun) {
  SceneDocument document;
  openPlannedScene(document, "compare-sns-dls");
  ASSERT_EQ(document.settings().method, Method::SaturationInNullSpace);
  const TrajectoryHistory& history = document.trajectory()->history;
  int slowed = -1;
  for (int k = 0; k + 1 < history.steps() && slowed < 0; ++k)
    if (history.taskScale(k) < 1.0)
      slowed = k;
  ASSERT_GE(slowed, 0) << "the scene is meant to slow the task";
  MatrixInspector inspector(document);
  const auto [j, xdot, qdot] = showCursor(document, inspector, slowed);
  expectEveryMatrixDrawn(inspector);
  const Eigen::MatrixXd scale = shownMatrix(inspector, "task_scale");
  const Eigen::VectorXd selection = shownMatrix(inspector, "W");
  const Eigen::VectorXd lower = shownMatrix(inspector, "rate_lower");
  const Eigen::VectorXd upper = shownMatrix(inspector, "rate_upper");
  ASSERT_FALSE(HasFailure());
  ASSERT_EQ(scale.size(), 1);
  EXPECT_EQ(scale(0, 0), history.taskScale(slowed));
  EXPECT_LT(scale(0, 0), 1.0);
  const std::uint32_t saturated = history.saturatedJointBits(slowed);
  const std::string note = matrixByKey(inspector.matrices(), "W")->note;
  for (int i = 0; i < selection.size(); ++i) {
    const bool held = (saturated & (1u << i)) != 0;
    EXPECT_EQ(selection[i], held ? 0.0 : 1.0) << "joint " << i + 1;
    EXPECT_EQ(note.find(std::to_string(i + 1)) != std::string::npos, held) << note;
    EXPECT_GE(qdot[i], lower[i] - 1e-12);
    EXPECT_LE(qdot[i], upper[i] + 1e-12);
  }
  // J q-dot = s x-dot, and the box is the run's (the position limits over its dt).
  EXPECT_TRUE(near(j * qdot, scale(0, 0) * xdot));
  EXPECT_TRUE(near(qdot, runRates(document)));
}

TEST(BeyondInspector, SdlsShowsTheDampingOfEachSingularDirection) {
  SceneDocument document;
  openPlannedScene(document, "compare-sdls-dls");
  ASSERT_EQ(document.settings().method, Method::SelectivelyDamped);
  const double gammaMax = document.settings().gammaMax;
  MatrixInspector inspector(document);
  int damped = 0;
  for (int k = 0; k + 1 < document.trajectory()->size(); k += 25) {
    SCOPED_TRACE("cursor " + std::to_string(k));
    const auto [j, xdot, qdot] = showCursor(document, inspector, k);
    const Eigen::VectorXd sigma = shownMatrix(inspector, "singular_values");
    const Eigen::VectorXd bounds = shownMatrix(inspector, "direction_bounds");
    const Eigen::VectorXd damping = shownMatrix(inspector, "direction_damping");
    ASSERT_FALSE(HasFailure());
    ASSERT_EQ(damping.size(), bounds.size());
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j, Eigen::ComputeThinU | Eigen::ComputeThinV);
    EXPECT_TRUE(near(sigma, svd.singularValues()));
    // q-dot is the sum of each direction's share scaled by its damping (before the total clamp).
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(j.cols());
    for (Eigen::Index i = 0; i < damping.size(); ++i) {
      EXPECT_GE(damping[i], 0.0);
      EXPECT_LE(damping[i], 1.0);
      EXPECT_LE(bounds[i], gammaMax + 1e-12);
      if (bounds[i] > 0.0)
        sum += damping[i] * (svd.matrixU().col(i).dot(xdot) / svd.singularValues()[i]) *
               svd.matrixV().col(i);
      damped += damping[i] < 1.0 ? 1 : 0;
    }
    if (qdot.cwiseAbs().maxCoeff() < gammaMax * (1.0 - 1e-9)) {
      EXPECT_TRUE(near(qdot, sum, 1e-7));
    }
    EXPECT_LE(qdot.cwiseAbs().maxCoeff(), gammaMax + 1e-12);
    EXPECT_TRUE(near(qdot, runRates(document)));
  }
  EXPECT_GT(damped, 0) << "the scene passes a singularity, where a direction is damped";
  expectEveryMatrixDrawn(inspector);
}

// q with a combining dot above (U+0307), which many fonts draw as a bare q or a box.
const QString kCombiningDot = QString(QChar(0x0307));

TEST(BeyondInspector, NoMethodShowsANameWithACombiningDot) {
  // Scenes with an additional task (priority, srpriority, config, augmented show J_c and
  // z-dot_d), with joint limits (wln) and with a rate bound (sns); every method in each.
  int named = 0;
  for (const char* scene : {"example-2.7", "compare-wln-joint-limits", "compare-sns-dls"}) {
    SceneDocument document;
    const QString problem = document.loadScenarioFile(QString(":/scenarios/") + scene + ".json");
    ASSERT_TRUE(problem.isEmpty()) << problem.toStdString();
    MatrixInspector inspector(document);
    for (const MethodInfo& info : methodCatalogue()) {
      SCOPED_TRACE(std::string(scene) + ", " + info.key);
      const QString refused = document.setMethod(info.method);
      ASSERT_TRUE(refused.isEmpty()) << refused.toStdString();
      inspector.refreshNow();
      for (const LabelledMatrix& matrix : inspector.matrices()) {
        EXPECT_FALSE(QString::fromStdString(shownName(matrix)).contains(kCombiningDot))
            << matrix.key << ": " << matrix.name;
        ++named;
      }
      // Every title on screen and the copied text as well; LaTeX keeps its \dot{q}.
      for (const QLabel* label : inspector.findChildren<QLabel*>())
        EXPECT_FALSE(label->text().contains(kCombiningDot)) << label->text().toStdString();
      EXPECT_FALSE(inspector.plainText().contains(kCombiningDot));
      const LabelledMatrix* rates = matrixByKey(inspector.matrices(), "qdot");
      ASSERT_NE(rates, nullptr) << "every method lists q-dot, failed or not";
      EXPECT_EQ(rates->name, "dq/dt");
      EXPECT_EQ(rates->latexName, "\\dot{q}");
    }
  }
  EXPECT_GT(named, 0);
}

}  // namespace
}  // namespace redlab::gui
