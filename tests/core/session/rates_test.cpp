// The session's rates mode (Examples 2.2-2.5): the arm stands still and the method resolves
// x-dot at the shown posture; dragging x-dot re-resolves it at once.
#include <gtest/gtest.h>

#include "session_helpers.h"

namespace redlab {
namespace {

using testing::shippedScenario;

TEST(SessionRates, Example22aShowsTheBooksJointRates) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.2a")}).ok());
  ASSERT_EQ(session.mode(), RunMode::Rates);
  const LiveStepResult& step = session.lastStep();
  ASSERT_TRUE(step.ok()) << step.message;
  // Eq. 2.25, the pseudo-inverse at q = (0.25, pi/12, pi/3) for x-dot = (0.5, 0).
  EXPECT_NEAR(step.jointRates[0], 0.4466, 5e-5);
  EXPECT_NEAR(step.jointRates[1], 0.0319, 5e-5);
  EXPECT_NEAR(step.jointRates[2], -0.1511, 5e-5);
  const Eigen::VectorXd posture = session.posture();
  session.step();
  EXPECT_EQ(session.posture(), posture) << "rates mode integrates nothing";
}

TEST(SessionRates, DraggingXDotReResolvesLinearly) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.2a")}).ok());
  const Eigen::VectorXd single = session.lastStep().jointRates;
  ASSERT_TRUE(session.apply(edit::SetTaskRate{Eigen::Vector2d(1.0, 0.0)}).ok());
  // The pseudo-inverse is linear in x-dot.
  EXPECT_LT((session.lastStep().jointRates - 2.0 * single).norm(), 1e-12);
  EXPECT_FALSE(session.apply(edit::SetTaskRate{Eigen::Vector2d(NAN, 0.0)}).ok());
}

TEST(SessionRates, ARowRankFailureAtASingularPostureIsSaidAtLoad) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.2b")}).ok());
  EXPECT_EQ(session.mode(), RunMode::Rates);
  ASSERT_EQ(session.settings().method, Method::RowRank);
  // Eq. 2.18 needs J J^T invertible, which it is not at q2 = 0 (Example 2.2 b).
  EXPECT_FALSE(session.lastStep().ok());
  EXPECT_TRUE(session.statusIsError());
  EXPECT_NE(session.status().find(methodInfo(Method::RowRank).title), std::string::npos);
  EXPECT_TRUE(session.lastStep().jointRates.allFinite());
  EXPECT_EQ(session.lastStep().jointRates, Eigen::Vector3d::Zero());
}

TEST(SessionRates, LeavingRatesModeStartsAtRestOnTheCurrentTip) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("example-2.2a")}).ok());
  ASSERT_TRUE(session.setMode(RunMode::Live).empty());
  EXPECT_LT(testing::tipDistance(session, session.target().head<2>()), 1e-12);
  const Eigen::VectorXd posture = session.posture();
  testing::runFrames(session, 30);
  EXPECT_LT((session.posture() - posture).norm(), 1e-9) << "nothing to chase";
}

}  // namespace
}  // namespace redlab
