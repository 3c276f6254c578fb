// The app's plan and path edits refuse a path's K_p dt at or past the integrator's stability
// bound, with the words a file gets (path_gain_stability.h), and leave the scene as it was.
#include <gtest/gtest.h>

#include <string>

#include "redlab/motion/path_gain_stability.h"
#include "redlab/session/lab_session.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::shippedScenario;

bool mentionsGain(const std::string& message) {
  return message.find("K_p\u00b7\u0394t = ") != std::string::npos &&
         message.find("lower path_gain or raise N") != std::string::npos;
}

TEST(PlanGainEdits, ANewNOrIntegratorMayNotMakeTheCircleUnstable) {
  LabSession session;
  ASSERT_TRUE(session.apply(edit::LoadScene{shippedScenario("cyclic-repeatability")}).ok());
  const TrajectoryPlan before = session.scenario().plan;  // K_p = 10, T = 25 s, N = 5000
  // N = 100: K_p dt = 2.5, past Euler's bound of 2 and inside RK4's of about 2.785.
  const EditOutcome euler = session.apply(edit::SetPlan{25.0, 100, 2.0, Integrator::Euler});
  EXPECT_FALSE(euler.ok());
  EXPECT_TRUE(mentionsGain(euler.error)) << euler.error;
  EXPECT_NE(euler.error.find("2.5 \u2265 2"), std::string::npos) << euler.error;
  EXPECT_EQ(session.scenario().plan.intervals, before.intervals) << "the scene is untouched";
  EXPECT_EQ(session.scenario().plan.integrator, before.integrator);
  const EditOutcome rk4 = session.apply(edit::SetPlan{25.0, 100, 2.0, Integrator::RungeKutta4});
  EXPECT_TRUE(rk4.ok()) << rk4.error;
  EXPECT_EQ(session.scenario().plan.intervals, 100);
  // From RK4 at N = 100, going back to Euler alone is refused too.
  EXPECT_FALSE(session.apply(edit::SetPlan{25.0, 100, 2.0, Integrator::Euler}).ok());
}

TEST(PlanGainEdits, ALineIgnoresTheGainUntilAPathIsDrawnOnIt) {
  LabSession session;  // the book's PRR arm on a line, K_p = 10 by default, T = 10 s
  // N = 4 on a line: dt = 2.5 s would give K_p dt = 25, but a line has no K_p.
  ASSERT_TRUE(session.apply(edit::SetPlan{10.0, 4, 2.0, Integrator::Euler}).ok());
  TrajectoryPath path;
  path.type = PathType::Polyline;
  path.points = {{0.9, 0.6}, {0.7, 0.9}};
  const EditOutcome drawn = session.apply(edit::SetPath{path});
  EXPECT_FALSE(drawn.ok());
  EXPECT_EQ(drawn.error.rfind("trajectory.path_gain: ", 0), 0u) << drawn.error;
  EXPECT_TRUE(mentionsGain(drawn.error)) << drawn.error;
  EXPECT_EQ(session.scenario().plan.path.type, PathType::Line);
  // With N = 1000 (K_p dt = 0.1) the same path is drawn.
  ASSERT_TRUE(session.apply(edit::SetPlan{10.0, 1000, 2.0, Integrator::Euler}).ok());
  EXPECT_TRUE(session.apply(edit::SetPath{path}).ok());
}

}  // namespace
}  // namespace redlab
