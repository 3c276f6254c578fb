// The status line after a run of sns says how far the joint-rate box slowed the task:
// the smallest task scale and the steps slowed, the same figures `redundancy-cli run`
// reports; a run of another method says nothing of a scale.
#include <gtest/gtest.h>

#include <string>

#include "redlab/motion/trajectory.h"
#include "redlab/session/lab_session.h"
#include "redlab/text/number_format.h"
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
  const std::string& status = session.status();
  EXPECT_NE(status.find("task scale s >= " + formatFixed(tally.minTaskScale, 3)), std::string::npos)
      << status;
  EXPECT_NE(status.find(std::to_string(tally.scaledSteps) + " steps slowed"), std::string::npos)
      << status;
}

TEST(RunSummaryScale, OtherMethodsSummariesHaveNoScale) {
  LabSession session;
  Scenario scene = shippedScenario("compare-sns-dls");
  scene.problem.settings.method = Method::DampedLeastSquares;
  scene.variants.clear();
  ASSERT_TRUE(session.apply(edit::LoadScene{scene}).ok());
  ASSERT_TRUE(session.planTrajectory().empty());
  EXPECT_EQ(session.status().find("task scale"), std::string::npos) << session.status();
}

}  // namespace
}  // namespace redlab
