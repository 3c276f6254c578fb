// The app's wording of the core's run summary (run_summary_text.h): each message as the status
// line has always said it, joined as one line, and what the document shows after a plan.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "controls/run_summary_text.h"
#include "document/scene_document.h"
#include "redlab/motion/run_summary.h"
#include "redlab/scenario/scenario.h"

namespace redlab::gui {
namespace {

std::string line(const std::vector<RunMessage>& messages) {
  return RunSummaryText::line(messages).toStdString();
}

TEST(RunSummaryText, ALineRunReadsAsTheStatusLineAlwaysSaidIt) {
  const RunMessage plan{RunMessageId::LinePlan, {1000LL, 10.0, 1000LL, 2.0}};
  EXPECT_EQ(line({plan, {RunMessageId::ReachedTarget, {1.2e-6}}}),
            "Trajectory of 1000 steps (T = 10, N = 1000, alpha = 2): reached the target, "
            "residual 0.001 mm");
  EXPECT_EQ(line({plan, {RunMessageId::MissedTarget, {0.01234}}}),
            "Trajectory of 1000 steps (T = 10, N = 1000, alpha = 2): did NOT reach the target, "
            "residual 12.3 mm");
  EXPECT_EQ(line({plan,
                  {RunMessageId::MethodFailed, {std::string("singular")}},
                  {RunMessageId::TaskScale, {0.5, 12LL}}}),
            "Trajectory of 1000 steps (T = 10, N = 1000, alpha = 2): the method failed: "
            "singular; task scale s >= 0.500 (12 steps slowed)");
}

TEST(RunSummaryText, APathRunGivesItsPathErrorAndDrift) {
  const RunMessage plan{RunMessageId::PathPlan,
                        {5000LL, 25.0, 5000LL, std::string("circle"), 10.0}};
  EXPECT_EQ(line({plan,
                  {RunMessageId::PathFollowed, {0.00042, 0.0001}},
                  {RunMessageId::CycleDrift, {0.25, 0.5}}}),
            "Trajectory of 5000 steps (T = 25, N = 5000, circle, K_p = 10): largest path error "
            "0.4 mm, ended 0.1 mm from the path's end; drift |q - q_1| per cycle: 0.25 0.5");
  EXPECT_EQ(RunSummaryText::phrase({RunMessageId::ClosedPathDrift, {0.095}}).toStdString(),
            "closed path: drift |q(T) - q_1| 0.095");
}

TEST(RunSummaryText, TheDocumentShowsThePlannedRunsSummaryWorded) {
  SceneDocument document;
  ASSERT_TRUE(document.loadScenario(loadScenarioFile(findScenario("example-2.6"))).isEmpty());
  ASSERT_TRUE(document.planTrajectory().isEmpty()) << document.statusMessage().toStdString();
  const std::vector<RunMessage>& summary = document.session().runSummary();
  ASSERT_FALSE(summary.empty());
  EXPECT_EQ(document.statusMessage(), RunSummaryText::line(summary));
  EXPECT_TRUE(document.statusMessage().startsWith("Trajectory of 1000 steps (T = 10, N = 1000"))
      << document.statusMessage().toStdString();
}

}  // namespace
}  // namespace redlab::gui
