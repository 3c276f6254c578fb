// The session's planned run (planned_run.h): a run installed with its report and summary, a
// cursor that stays on the run, real-time playback, and nothing left once it is dropped.
#include <gtest/gtest.h>

#include "redlab/motion/run_report.h"
#include "redlab/session/planned_run.h"
#include "session_helpers.h"

namespace redlab {
namespace {

using testing::shippedScenario;

TEST(PlannedRun, InstallsARunWithItsSummaryAndPlaysItBack) {
  const Scenario s = shippedScenario("cyclic-repeatability");
  TrajectoryResult run = runTrajectory(s);
  const int samples = run.size();
  RunReport report = reportRun(s.problem, s.plan, s.obstacles, run);
  PlannedRun planned;
  planned.install(std::move(run), report, s.plan, false);
  ASSERT_TRUE(planned.trajectory().has_value());
  ASSERT_TRUE(planned.report().has_value());
  EXPECT_EQ(planned.report()->cycleDrift, report.cycleDrift);
  // The summary: the plan along the circle, then how closely it was followed, then the drift.
  const std::vector<RunMessage>& said = planned.summary().messages;
  ASSERT_GE(said.size(), 3u);
  EXPECT_EQ(said[0].id, RunMessageId::PathPlan);
  EXPECT_EQ(said[0].count(0), samples - 1);
  EXPECT_EQ(said[1].id, RunMessageId::PathFollowed);
  EXPECT_EQ(said.back().id, RunMessageId::CycleDrift);
  EXPECT_EQ(said.back().args.size(), report.cycleDrift.size());
  EXPECT_EQ(planned.cyclePostures().size(), static_cast<std::size_t>(s.plan.path.cycles));
  EXPECT_FALSE(planned.outline().empty());
  EXPECT_TRUE(planned.desiredPositionAtCursor().has_value());

  // The cursor stays on the run; playback moves it dt of the run's time per call.
  planned.setCursor(samples + 10);
  EXPECT_EQ(planned.cursor(), samples - 1);
  planned.setCursor(-3);
  EXPECT_EQ(planned.cursor(), 0);
  const double interval = s.plan.period / s.plan.intervals;
  EXPECT_EQ(planned.advance(10.5 * interval, interval), 10);
  EXPECT_EQ(planned.advance(1e9, interval), samples - 1);

  EXPECT_TRUE(planned.drop());
  EXPECT_FALSE(planned.trajectory().has_value());
  EXPECT_FALSE(planned.report().has_value());
  EXPECT_TRUE(planned.summary().messages.empty());
  EXPECT_TRUE(planned.cyclePostures().empty());
  EXPECT_FALSE(planned.drop());
}

}  // namespace
}  // namespace redlab
