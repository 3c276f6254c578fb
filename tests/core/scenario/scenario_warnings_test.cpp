// Scenario files that are accepted with a warning, and what each warning says.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "redlab/environment/collision_check.h"
#include "redlab/methods/tasks/obstacle_task.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "sample_arms.h"
#include "scenario_test_documents.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

using scenario_test::edited;
using scenario_test::kBase;

TEST(ScenarioWarnings, BaseDocumentLoadsAndRuns) {
  const Scenario scenario = parseScenario(kBase, "base.json");
  ASSERT_EQ(scenario.warnings.size(), 1u);
  EXPECT_EQ(scenario.warnings[0].rfind("cost:", 0), 0u) << scenario.warnings[0];
  EXPECT_EQ(scenario.problem.tasks.size(), 2u);
  EXPECT_FALSE(runTrajectory(scenario).failed);
}

TEST(ScenarioWarnings, NegativeBufferIsTakenAsItsMagnitude) {
  const Scenario scenario =
      parseScenario(edited("\"buffer\": 0.02", "\"buffer\": -0.02"), "b.json");
  EXPECT_DOUBLE_EQ(scenario.problem.model.joints[2].limits->buffer, 0.02);
  ASSERT_EQ(scenario.warnings.size(), 2u);
  EXPECT_EQ(scenario.warnings[0].rfind("arm.joints[2].limits.buffer: negative buffer", 0), 0u)
      << scenario.warnings[0];
}

TEST(ScenarioWarnings, ExplainWhatIsIgnored) {
  const auto warningsOf = [](const std::string& text) {
    return parseScenario(text, "w.json").warnings;
  };
  const auto mentions = [](const std::vector<std::string>& warnings, const std::string& what) {
    return std::any_of(warnings.begin(), warnings.end(),
                       [&](const std::string& w) { return w.find(what) != std::string::npos; });
  };
  EXPECT_TRUE(mentions(warningsOf(edited("\"name\": \"config\"", "\"name\": \"dls\"")),
                       "does not use additional tasks"));
  EXPECT_TRUE(mentions(warningsOf(edited("[0.1, 0.2, 0.0]", "[0.1, 0.2, 0.5]")),
                       "starts outside its limits"));
  EXPECT_TRUE(
      mentions(warningsOf(edited("\"deceleration\": 2", "\"deceleration\": 0.5")), "alpha < 1"));
  EXPECT_TRUE(mentions(
      warningsOf(edited(
          ", {\"type\": \"obstacles\", \"weight\": 1000, \"critical_point\": \"clamp\"}", "")),
      "does not avoid them"));
}

}  // namespace
}  // namespace redlab
