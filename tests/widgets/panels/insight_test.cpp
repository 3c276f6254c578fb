// The SVD panel, the matrix inspector and their Qt-free helpers against the core: the numbers
// shown must be the core's (Example 2.2 as the book prints it), a singular posture must be
// reported as such, and det(J_a) must cross zero at the algorithmic singularity of Example 2.3.
#include <gtest/gtest.h>

#include <QApplication>
#include <QClipboard>
#include <QPushButton>
#include <QTest>
#include <QTextDocument>

#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

#include "canvas/arm_canvas.h"
#include "controls/status_label.h"
#include "document/scene_document.h"
#include "matrix_assertions.h"
#include "panels/matrix_inspector.h"
#include "panels/status_readout.h"
#include "panels/svd_panel.h"
#include "redlab/kinematics/jacobian_analysis.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/methods/jacobian_insight.h"
#include "redlab/methods/solvers/pseudo_inverse.h"
#include "redlab/text/matrix_text.h"
#include "sample_arms.h"

namespace redlab::gui {
namespace {

void loadExample(SceneDocument& document, const QString& name) {
  const QString problem = document.loadScenarioFile(":/scenarios/" + name + ".json");
  ASSERT_TRUE(problem.isEmpty()) << problem.toStdString();
}

const LabelledMatrix* findMatrix(const MatrixInspector& inspector, const std::string& name) {
  for (const LabelledMatrix& matrix : inspector.matrices())
    if (matrix.name == name)
      return &matrix;
  return nullptr;
}

TEST(MatrixInspector, ShowsTheCoresMatricesForExample22a) {
  SceneDocument document;
  loadExample(document, "example-2.2a");
  ASSERT_EQ(document.mode(), RunMode::Rates);
  MatrixInspector inspector(document);
  inspector.refreshNow();

  const Eigen::MatrixXd jacobian = endEffectorJacobian(document.model(), document.posture());
  PseudoInverseSolver solver(PseudoInverseOptions{-1.0, true});
  const PseudoInverseResult core = solver.solve(jacobian, document.taskRate());
  ASSERT_TRUE(core.ok());

  const LabelledMatrix* shownJacobian = findMatrix(inspector, "J_e");
  const LabelledMatrix* shownInverse = findMatrix(inspector, "J_e⁺");
  const LabelledMatrix* shownRates = findMatrix(inspector, "dq/dt");
  ASSERT_NE(shownJacobian, nullptr);
  ASSERT_NE(shownInverse, nullptr);
  ASSERT_NE(shownRates, nullptr);
  EXPECT_TRUE(samples::matricesNear(shownJacobian->value, jacobian, 1e-12));
  EXPECT_TRUE(samples::matricesNear(shownInverse->value, core.pseudoInverse, 1e-12));
  EXPECT_TRUE(samples::matricesNear(shownRates->value, core.jointRates, 1e-12));

  const std::string text = inspector.plainText().toStdString();
  // q-dot of Eq. 2.25 as the book prints it.
  for (const char* printed : {"0.4466", "0.0319", "-0.1511"})
    EXPECT_NE(text.find(printed), std::string::npos) << printed << " missing from\n" << text;
  for (Eigen::Index i = 0; i < core.pseudoInverse.rows(); ++i)
    for (Eigen::Index j = 0; j < core.pseudoInverse.cols(); ++j)
      EXPECT_NE(text.find(formatEntry(core.pseudoInverse(i, j))), std::string::npos)
          << "J+(" << i << ", " << j << ")";
  EXPECT_NE(text.find(formatMatrixText(*shownInverse)), std::string::npos);

  QTest::mouseClick(inspector.copyTextButton(), Qt::LeftButton);
  EXPECT_EQ(QApplication::clipboard()->text(), inspector.plainText());
  QTest::mouseClick(inspector.copyLatexButton(), Qt::LeftButton);
  const QString latex = QApplication::clipboard()->text();
  EXPECT_EQ(latex, inspector.latexText());
  EXPECT_TRUE(latex.contains("\\begin{bmatrix}"));
  EXPECT_TRUE(latex.contains("\\end{bmatrix}"));
  EXPECT_TRUE(latex.contains("-0.1511"));
}

TEST(MatrixInspector, SplitsTheNullSpaceRatesIntoTheirTwoParts) {
  SceneDocument document;
  loadExample(document, "example-2.2a");
  ResolverSettings settings = document.settings();
  settings.method = Method::NullSpace;
  ASSERT_TRUE(document.setSettings(settings).isEmpty());
  MatrixInspector inspector(document);
  inspector.refreshNow();

  const LabelledMatrix* particular = findMatrix(inspector, "J_e⁺ẋ");
  const LabelledMatrix* homogeneous = findMatrix(inspector, "(I − J_e⁺J_e)v");
  const LabelledMatrix* projector = findMatrix(inspector, "I − J_e⁺J_e");
  const LabelledMatrix* rates = findMatrix(inspector, "dq/dt");
  ASSERT_TRUE(particular && homogeneous && projector && rates);
  EXPECT_TRUE(samples::matricesNear(rates->value, particular->value + homogeneous->value, 1e-12));
  // The projector maps into N(J_e): J_e (I - J^+ J) = 0 (Eq. 2.20).
  const Eigen::MatrixXd jacobian = endEffectorJacobian(document.model(), document.posture());
  EXPECT_LT(samples::maxAbs(jacobian * projector->value), 1e-12);
}

TEST(MatrixInspector, Example27AtTheEndShowsTheWeightOfTheTaskTheStatusCallsActive) {
  // Once, at t = 10 s, the status said "active: none" beside W_c = 19.9.
  SceneDocument document;
  loadExample(document, "example-2.7");
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  document.setCursor(document.trajectory()->size() - 1);
  MatrixInspector inspector(document);
  inspector.refreshNow();
  const LabelledMatrix* weights = findMatrix(inspector, "W_c");
  ASSERT_NE(weights, nullptr);
  ASSERT_EQ(weights->value.size(), 3);
  EXPECT_NEAR(weights->value(1), 19.9, 0.05);
  EXPECT_EQ(weights->value(1), document.session().shownRates().extra.weights[1]);
  ArmCanvas canvas(document);
  StatusReadout readout(document, canvas);
  readout.refresh();
  EXPECT_TRUE(readout.text().contains("active: joint limits")) << readout.text().toStdString();
}

// The status line takes rich text: an escaped ">=" without any tag (the status of an sns run)
// showed as "&gt;=" when Qt guessed plain text.
TEST(StatusLabel, ShowsAnEscapedComparisonAsItsCharacter) {
  StatusLabel label;
  label.resize(800, 60);
  label.showText(QString("task scale s >= 0.950 (7 steps slowed)").toHtmlEscaped());
  EXPECT_EQ(label.textFormat(), Qt::RichText);
  QTextDocument shown;
  shown.setHtml(label.text());
  EXPECT_EQ(shown.toPlainText(), "task scale s >= 0.950 (7 steps slowed)");
}

TEST(SvdPanel, ReportsTheSingularPostureOfExample22b) {
  SceneDocument document;
  loadExample(document, "example-2.2b");
  ASSERT_TRUE(document.setPosture(Eigen::Vector3d(0.25, kPi / 2.0, 0.0)).isEmpty());
  SvdPanel panel(document);
  panel.refreshNow();

  const Eigen::VectorXd& sigma = panel.analysis().singularValues;
  ASSERT_EQ(sigma.size(), 2);
  EXPECT_LT(sigma.minCoeff(), 1e-9);
  EXPECT_TRUE(panel.showsSingularity());
  EXPECT_TRUE(panel.summaryText().contains("Singular: rank 1 < 2"))
      << panel.summaryText().toStdString();
  EXPECT_LT(panel.manipulability(), 1e-9);
  EXPECT_FALSE(panel.summaryText().contains("nan", Qt::CaseInsensitive));
}

TEST(SvdPanel, ShowsTheSingularValuesOfTheCoreAtExample22a) {
  SceneDocument document;
  loadExample(document, "example-2.2a");
  SvdPanel panel(document);
  panel.refreshNow();

  const JacobianAnalysis core =
      analyzeJacobian(endEffectorJacobian(document.model(), document.posture()));
  EXPECT_TRUE(samples::matricesNear(panel.analysis().singularValues, core.singularValues, 1e-12));
  EXPECT_NEAR(panel.analysis().conditionNumber, core.conditionNumber, 1e-12);
  EXPECT_NEAR(panel.manipulability(), core.manipulability, 1e-12);
  EXPECT_FALSE(panel.showsSingularity());
  const QString summary = panel.summaryText();
  for (Eigen::Index i = 0; i < core.singularValues.size(); ++i)
    EXPECT_TRUE(summary.contains(QString::number(core.singularValues[i], 'f', 4)));
  EXPECT_TRUE(summary.contains(QString::number(core.conditionNumber, 'f', 4)));
  // The marks sit on the curves of Eq. 2.48 at the current singular values.
  QCPGraph* exactMarks = panel.gainPlot()->graph(2);
  ASSERT_EQ(exactMarks->data()->size(), 2);
  for (int i = 0; i < 2; ++i) {
    const double s = exactMarks->data()->at(i)->key;
    EXPECT_NEAR(exactMarks->data()->at(i)->value,
                std::min(1.0 / s, panel.gainPlot()->yAxis->range().upper), 1e-12);
  }
}

TEST(JacobianInsight, ManipulabilityIsTheRootOfDetJJt) {
  for (std::uint32_t seed = 1; seed <= 40; ++seed) {
    const int n = 2 + static_cast<int>(seed % 5);
    const ArmModel arm = samples::randomArm(seed, n);
    const Eigen::VectorXd q = samples::randomPosture(arm, seed + 1000);
    for (TaskSpace space : {TaskSpace::Position, TaskSpace::PositionOrientation}) {
      SCOPED_TRACE(testing::Message() << "seed " << seed << " n " << n);
      const Eigen::MatrixXd j = endEffectorJacobian(arm, q, space);
      if (j.rows() > j.cols())
        continue;
      const double expected = std::sqrt((j * j.transpose()).determinant());
      EXPECT_NEAR(manipulability(j), expected, 1e-9 * std::max(1.0, expected));
    }
  }
}

TEST(JacobianInsight, CurveSamplesAgreeWithSingularValueMap) {
  for (double lambda : {0.0, 0.05, 0.3}) {
    const double clip = 12.0;
    const SingularValueCurves curves = sampleSingularValueMaps(1.5, lambda, clip, 200);
    ASSERT_EQ(curves.sigma.size(), curves.exact.size());
    ASSERT_EQ(curves.sigma.size(), curves.damped.size());
    EXPECT_TRUE(std::is_sorted(curves.sigma.begin(), curves.sigma.end()));
    for (std::size_t i = 0; i < curves.sigma.size(); ++i) {
      const SingularValueMap map = singularValueMap(curves.sigma[i], lambda);
      EXPECT_EQ(curves.damped[i], map.damped);
      if (map.exact <= clip * (1.0 + 1e-12))
        EXPECT_EQ(curves.exact[i], map.exact);
      else
        EXPECT_TRUE(std::isnan(curves.exact[i]));
    }
    // The exact curve reaches the clip height, and the damped peak 1/(2 lambda) is sampled.
    const auto top = std::find(curves.sigma.begin(), curves.sigma.end(), 1.0 / clip);
    EXPECT_NE(top, curves.sigma.end());
    if (lambda > 0.0) {
      EXPECT_NEAR(*std::max_element(curves.damped.begin(), curves.damped.end()),
                  dampedGainBound(lambda), 1e-12);
    }
  }
}

TEST(JacobianInsight, AugmentedDeterminantChangesSignAtTheAlgorithmicSingularity) {
  SceneDocument document;
  loadExample(document, "example-2.3");
  const RedundancyProblem& problem = document.scenario().problem;
  ASSERT_EQ(problem.settings.method, Method::Augmented);
  const Eigen::VectorXd start = document.posture();

  // J_a = [J_e; J_c] with J_c = [0 1 1] of the orientation task: its determinant depends on
  // q2 only, so the algorithmic singularity is met by turning q2 past pi/2.
  constexpr int kSteps = 61;
  Eigen::MatrixXd postures(3, kSteps);
  for (int k = 0; k < kSteps; ++k) {
    postures.col(k) = start;
    postures(1, k) = start[1] + (kPi / 2.0 + 0.4 - start[1]) * k / (kSteps - 1);
  }
  const std::vector<double> determinants = augmentedDeterminants(problem, postures);
  ASSERT_EQ(static_cast<int>(determinants.size()), kSteps);
  TaskBlock orientation;
  problem.tasks.front()->evaluate(problem.model, start, {}, orientation);
  int crossings = 0;
  for (int k = 0; k < kSteps; ++k) {
    const Eigen::VectorXd q = postures.col(k);
    Eigen::MatrixXd augmented(3, 3);
    augmented << endEffectorJacobian(problem.model, q), orientation.jacobian;
    EXPECT_NEAR(determinants[k], augmented.determinant(), 1e-12) << "sample " << k;
    EXPECT_NEAR(augmentedDeterminant(problem, q), determinants[k], 0.0);
    if (k > 0 && determinants[k - 1] > 0.0 && determinants[k] <= 0.0) {
      ++crossings;
      // J_e keeps full rank there: the singularity is algorithmic, not kinematic.
      EXPECT_GT(analyzeJacobian(endEffectorJacobian(problem.model, q)).singularValues[1], 0.1);
    }
  }
  EXPECT_GT(determinants.front(), 0.0);
  EXPECT_LT(determinants.back(), 0.0);
  EXPECT_EQ(crossings, 1);

  // Turning q3 toward -pi/2, which the scenario's text suggests, leaves det(J_a) unchanged.
  Eigen::MatrixXd elbow(3, 2);
  elbow.col(0) = start;
  elbow.col(1) = start;
  elbow(2, 1) = -kPi / 2.0;
  const std::vector<double> elbowDeterminants = augmentedDeterminants(problem, elbow);
  EXPECT_NEAR(elbowDeterminants[0], elbowDeterminants[1], 1e-12);
}

TEST(SvdPanel, ShowsDetJaForTheAugmentedMethodOnly) {
  SceneDocument document;
  loadExample(document, "example-2.3");
  SvdPanel panel(document);
  panel.show();
  panel.refreshNow();
  EXPECT_TRUE(panel.determinantPlot()->isVisible());
  const double det = augmentedDeterminant(document.scenario().problem, document.posture());
  EXPECT_TRUE(panel.summaryText().contains(QString::number(det, 'f', 4)));
  EXPECT_EQ(panel.determinantPlot()->graph(0)->data()->size(), 1);

  loadExample(document, "example-2.2a");
  panel.refreshNow();
  EXPECT_FALSE(panel.determinantPlot()->isVisible());
  EXPECT_FALSE(panel.summaryText().contains("det(Ja)"));
}

}  // namespace
}  // namespace redlab::gui
