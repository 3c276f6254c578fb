// Compare mode in the session: ghosts follow the same target live, run the same plan through
// compareVariants() in trajectory mode, and each row matches a separate run.
#include <gtest/gtest.h>

#include <limits>

#include "redlab/kinematics/kinematics.h"
#include "redlab/session/lab_defaults.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::runFrames;
using testing::shippedScenario;

TEST(SessionCompare, ShippedPairRowsMatchSeparateRuns) {
  LabSession session;
  const Scenario scenario = shippedScenario("compare-obstacle-avoidance");
  ASSERT_TRUE(session.apply(edit::LoadScene{scenario}).ok());
  ASSERT_EQ(session.ghosts().size(), 2u);
  ASSERT_TRUE(session.planTrajectory().empty());
  const std::vector<ComparisonFigures> rows = session.comparison();
  ASSERT_EQ(rows.size(), 3u);
  std::vector<RedundancyProblem> problems = {scenario.problem};
  for (const ScenarioVariant& variant : scenario.variants)
    problems.push_back(variantProblem(scenario, variant));
  for (std::size_t i = 0; i < rows.size(); ++i) {
    SCOPED_TRACE(rows[i].label);
    const TrajectoryResult alone = runTrajectory(problems[i], scenario.plan, scenario.obstacles);
    const ComparisonFigures expected = figuresOf(rows[i].label, scenario.problem.model, alone,
                                                 scenario.obstacles, labCollisionOptions());
    EXPECT_DOUBLE_EQ(rows[i].finalError, expected.finalError);
    EXPECT_DOUBLE_EQ(rows[i].largestDeviation, expected.largestDeviation);
    EXPECT_DOUBLE_EQ(rows[i].largestJointRate, expected.largestJointRate);
    EXPECT_EQ(rows[i].collidingSteps, expected.collidingSteps);
    EXPECT_DOUBLE_EQ(rows[i].smallestClearance, expected.smallestClearance);
    EXPECT_GT(rows[i].solveMillis, 0.0);
  }
  EXPECT_EQ(rows[0].collidingSteps, 0) << "with avoidance";
  EXPECT_GT(rows[1].collidingSteps, 0) << "without";
  // At the cursor, each ghost shows its own run's posture.
  session.setCursor(500);
  const TrajectoryResult ghostRun = runTrajectory(problems[1], scenario.plan, scenario.obstacles);
  EXPECT_EQ(session.ghosts()[0].posture, ghostRun.history.q().col(500));
}

TEST(SessionCompare, GhostsFollowTheTargetLiveWithTheirOwnMethod) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::SetTaskEnabled{SessionTask::Obstacles, false}).ok());
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::DampedLeastSquares}).ok());
  const EditOutcome added = session.apply(edit::AddVariant{"dls"});
  ASSERT_TRUE(added.ok());
  EXPECT_EQ(added.undoText, "Add compared method");
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::PseudoInverse}).ok());
  ASSERT_EQ(session.ghosts().size(), 1u);
  EXPECT_EQ(session.ghosts()[0].problem.settings.method, Method::DampedLeastSquares);
  const Eigen::Vector2d target(0.7, 0.55);
  ASSERT_TRUE(session.apply(edit::MoveTarget{target}).ok());
  runFrames(session, 300);
  const GhostArm& ghost = session.ghosts()[0];
  EXPECT_LT(
      (forwardKinematics(session.model(), ghost.posture, TaskSpace::Position) - target).norm(),
      1e-3);
  EXPECT_EQ(ghost.trace.size(), session.trace().size()) << "on the same clock";
  EXPECT_NE(ghost.posture, session.posture()) << "DLS and the pseudo-inverse differ";
  const std::vector<ComparisonFigures> rows = session.comparison();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].label, "scene: pinv");
  EXPECT_LT(rows[1].finalError, 1e-3);
  EXPECT_GT(rows[1].largestJointRate, 0.0);
}

TEST(SessionCompare, AVariantThatCannotRunGetsAFailedRowAndTheOthersRun) {
  LabSession session;
  // The augmented method needs n - m = 1 task row; the default scene has 3 + 3.
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::Augmented}).ok());
  ASSERT_TRUE(session.apply(edit::AddVariant{"augmented"}).ok());
  ASSERT_TRUE(session.apply(edit::SetMethod{Method::ConfigurationControl}).ok());
  ASSERT_TRUE(session.planTrajectory().empty()) << session.status();
  const std::vector<ComparisonFigures> rows = session.comparison();
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_FALSE(rows[0].failed);
  EXPECT_TRUE(rows[1].failed);
  EXPECT_FALSE(rows[1].message.empty());
  // The run stops at its first step and says why; the ghost stays at the start.
  ASSERT_TRUE(session.ghosts()[0].run.has_value());
  EXPECT_TRUE(session.ghosts()[0].run->failed);
  EXPECT_EQ(session.ghosts()[0].run->size(), 1);
}

TEST(SessionCompare, BeforeTheFirstFrameEachRowShowsTheDistanceTheStatusShows) {
  // Once, after a compare example was loaded in live mode, the table said
  // error 0.00 while the arm was 353.55 mm from its target, and "Min clearance 0.00" with no
  // obstacle at all. A compare example now opens on its runs; switching to live mode restarts
  // every arm there, and the table says so.
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("compare-pinv-dls")}).ok());
  ASSERT_EQ(session.mode(), RunMode::Trajectory);
  const std::vector<ComparisonFigures> runRows = session.comparison();
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  for (const GhostArm& ghost : session.ghosts())
    EXPECT_EQ(ghost.posture, session.livePosture()) << ghost.label;
  const double distance = testing::tipDistance(session, session.target().head<2>());
  ASSERT_GT(distance, 0.1);
  ASSERT_TRUE(session.obstacles().empty());
  const std::vector<ComparisonFigures> rows = session.comparison();
  ASSERT_GE(rows.size(), 2u);
  for (const ComparisonFigures& row : rows) {
    SCOPED_TRACE(row.label);
    EXPECT_DOUBLE_EQ(row.finalError, distance);
    EXPECT_EQ(row.smallestClearance, std::numeric_limits<double>::infinity()) << "not 0";
  }
  runFrames(session, 5);
  for (const ComparisonFigures& row : session.comparison())
    EXPECT_LT(row.finalError, distance) << row.label;
  // Back to the runs: their figures again.
  ASSERT_TRUE(session.setMode(RunMode::Trajectory).empty());
  const std::vector<ComparisonFigures> back = session.comparison();
  ASSERT_EQ(back.size(), runRows.size());
  for (std::size_t i = 0; i < back.size(); ++i) {
    EXPECT_EQ(back[i].finalError, runRows[i].finalError) << back[i].label;
    EXPECT_EQ(back[i].largestDeviation, runRows[i].largestDeviation) << back[i].label;
  }
}

TEST(SessionCompare, AtMostFourVariantsAndRemovalByIndex) {
  LabSession session;
  for (int i = 0; i < 4; ++i)
    ASSERT_TRUE(session.apply(edit::AddVariant{}).ok());
  const EditOutcome fifth = session.apply(edit::AddVariant{});
  EXPECT_FALSE(fifth.ok());
  EXPECT_NE(fifth.error.find("at most 4"), std::string::npos) << fifth.error;
  EXPECT_FALSE(session.apply(edit::RemoveVariant{7}).ok());
  ASSERT_TRUE(session.apply(edit::RemoveVariant{0}).ok());
  EXPECT_EQ(session.ghosts().size(), 3u);
  EXPECT_EQ(session.scenario().variants.size(), 3u);
}

}  // namespace
}  // namespace redlab
