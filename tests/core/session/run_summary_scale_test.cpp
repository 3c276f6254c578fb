// The run summary after a run of sns says how far the joint-rate box slowed the task:
// the smallest task scale and the steps slowed, the same figures `redundancy-cli run`
// reports; a run of another method says nothing of a scale.
#include <gtest/gtest.h>

#include <string>

#include "redlab/motion/trajectory.h"
#include "redlab/session/lab_session.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::shippedScenario;

TEST(RunSummaryScale, AnSnsRunsSummaryGivesTheSmallestScale) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("compare-sns-dls")}).ok());
  ASSERT_EQ(session.settings().method, Method::SaturationInNullSpace);
  const std::string refused = session.planTrajectory();
  ASSERT_TRUE(refused.empty()) << refused;
  ASSERT_TRUE(session.trajectory().has_value());
  const SaturationTally tally = tallySaturation(session.trajectory()->history);
  ASSERT_LT(tally.minTaskScale, 1.0);
  const RunMessage* scale = testing::said(session, RunMessageId::TaskScale);
  ASSERT_NE(scale, nullptr);
  EXPECT_EQ(scale->number(0), tally.minTaskScale);
  EXPECT_EQ(scale->count(1), tally.scaledSteps);
}

TEST(RunSummaryScale, OtherMethodsSummariesHaveNoScale) {
  LabSession session;
  Scenario scene = shippedScenario("compare-sns-dls");
  scene.problem.settings.method = Method::DampedLeastSquares;
  scene.variants.clear();
  ASSERT_TRUE(session.apply(edit::LoadScene{scene}).ok());
  ASSERT_TRUE(session.planTrajectory().empty());
  EXPECT_FALSE(session.runSummary().empty());
  EXPECT_EQ(testing::said(session, RunMessageId::TaskScale), nullptr);
}

}  // namespace
}  // namespace redlab
