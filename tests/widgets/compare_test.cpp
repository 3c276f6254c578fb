// Compare mode in the app: ghost arms follow the same target live, run the same plan in
// trajectory mode, and the table's rows match separate runs of each method.
#include <gtest/gtest.h>

#include <QPushButton>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTest>

#include "compare_panel.h"
#include "redlab/kinematics.h"
#include "scenario_library.h"
#include "scene_document.h"

namespace redlab::gui {
namespace {

TEST(CompareMode, ShippedPairRowsMatchSeparateRuns) {
  SceneDocument document;
  const Scenario scenario = readScenario(":/scenarios/compare-obstacle-avoidance.json");
  ASSERT_TRUE(document.loadScenario(scenario).isEmpty());
  ASSERT_EQ(document.ghosts().size(), 2u);
  ASSERT_TRUE(document.planTrajectory().isEmpty());
  const std::vector<ComparisonFigures> rows = document.comparison();
  ASSERT_EQ(rows.size(), 3u);
  // Each row is the method's own run, as the core computes it alone.
  std::vector<RedundancyProblem> problems = {scenario.problem};
  for (const ScenarioVariant& variant : scenario.variants)
    problems.push_back(variantProblem(scenario, variant));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].label);
    const TrajectoryResult alone = runTrajectory(problems[i], scenario.plan);
    const ComparisonFigures expected =
        figuresOf(rows[i].label, scenario.problem.model, alone, scenario.obstacles,
                  SceneDocument::collisionOptions());
    EXPECT_DOUBLE_EQ(rows[i].finalError, expected.finalError);
    EXPECT_DOUBLE_EQ(rows[i].largestDeviation, expected.largestDeviation);
    EXPECT_DOUBLE_EQ(rows[i].largestJointRate, expected.largestJointRate);
    EXPECT_EQ(rows[i].collidingSteps, expected.collidingSteps);
    EXPECT_DOUBLE_EQ(rows[i].smallestClearance, expected.smallestClearance);
  }
  EXPECT_EQ(rows[0].collidingSteps, 0) << "with avoidance";
  EXPECT_GT(rows[1].collidingSteps, 0) << "without";
  // At the cursor, each ghost shows its own run's posture.
  document.setCursor(500);
  const TrajectoryResult ghostRun = runTrajectory(problems[1], scenario.plan);
  EXPECT_EQ(document.ghosts()[0].posture, ghostRun.history.q.col(500));
}

TEST(CompareMode, GhostsFollowTheDraggedTargetLive) {
  SceneDocument document;
  ASSERT_TRUE(document.setTaskEnabled(SceneTask::Obstacles, false).isEmpty());
  ASSERT_TRUE(document.setMethod(Method::DampedLeastSquares).isEmpty());
  ASSERT_TRUE(document.addVariant("dls").isEmpty());
  ASSERT_TRUE(document.setMethod(Method::PseudoInverse).isEmpty());
  ASSERT_EQ(document.ghosts().size(), 1u);
  EXPECT_EQ(document.ghosts()[0].problem.settings.method, Method::DampedLeastSquares);
  const Eigen::Vector2d target(0.7, 0.55);
  ASSERT_TRUE(document.setTarget(target).isEmpty());
  for (int k = 0; k < 300; ++k)
    document.step();
  const Eigen::VectorXd& ghost = document.ghosts()[0].posture;
  EXPECT_LT((forwardKinematics(document.model(), ghost, TaskSpace::Position) - target).norm(),
            1e-3);
  EXPECT_LT((document.endEffector().head<2>() - target).norm(), 1e-3);
  const std::vector<ComparisonFigures> rows = document.comparison();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_LT(rows[1].finalError, 1e-3);
  EXPECT_GT(rows[1].largestJointRate, 0.0);
}

TEST(CompareMode, PanelShowsOneRowPerArmAndAddsTheCurrentMethod) {
  SceneDocument document;
  ComparePanel panel(document);
  QObject::connect(&panel, &ComparePanel::addVariantRequested, &document,
                   [&document](const QString& label) { document.addVariant(label); });
  EXPECT_EQ(panel.table()->rowCount(), 0) << "compare mode starts off";
  QTest::mouseClick(panel.addButton(), Qt::LeftButton);
  ASSERT_EQ(document.ghosts().size(), 1u);
  panel.refresh();
  EXPECT_EQ(panel.table()->rowCount(), 2);
  EXPECT_TRUE(panel.table()->item(1, 0)->text().contains("config"));
  // Undo-able and savable: the variant is part of the scenario.
  const Scenario saved = parseScenario(toJson(document.currentScenario()), "<saved>");
  EXPECT_EQ(saved.variants.size(), 1u);
  ASSERT_TRUE(document.removeVariant(0).isEmpty());
  EXPECT_TRUE(document.ghosts().empty());
}

}  // namespace
}  // namespace redlab::gui
