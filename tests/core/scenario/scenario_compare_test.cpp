// A scenario's compare variants: up to four, read in order.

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

TEST(ScenarioCompare, FourVariantsAreAcceptedInOrder) {
  const std::string text =
      edited("\"task_space\": \"position\",",
             "\"task_space\": \"position\", \"compare\": ["
             "{\"label\": \"a\", \"method\": {\"name\": \"dls\", \"lambda\": 0.2}}, "
             "{\"label\": \"b\", \"method\": {\"name\": \"pinv\"}}, "
             "{\"label\": \"c\", \"method\": {\"name\": \"rowrank\"}}, "
             "{\"label\": \"d\", \"method\": {\"name\": \"config\"}}],");
  const Scenario scenario = parseScenario(text, "four.json");
  ASSERT_EQ(scenario.variants.size(), 4u);
  EXPECT_EQ(scenario.variants[0].label, "a");
  EXPECT_EQ(scenario.variants[0].settings.method, Method::DampedLeastSquares);
  EXPECT_DOUBLE_EQ(scenario.variants[0].settings.lambda, 0.2);
  EXPECT_EQ(scenario.variants[3].label, "d");
  EXPECT_EQ(scenario.variants[3].settings.method, Method::ConfigurationControl);
}

}  // namespace
}  // namespace redlab
