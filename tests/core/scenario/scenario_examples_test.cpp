// The shipped files of the book's examples reproduce its final postures.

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

using samples::shipped;
using scenario_test::expectPrintedEntries;

struct BookExample {
  const char* name;
  std::vector<double> finalPosture;
  std::vector<double> target;
};

void PrintTo(const BookExample& example, std::ostream* out) {
  *out << example.name;
}

class ScenarioExamples : public ::testing::TestWithParam<BookExample> {};

TEST_P(ScenarioExamples, ReproduceTheBooksFinalPosture) {
  const BookExample& example = GetParam();
  const Scenario scenario = shipped(example.name);
  EXPECT_TRUE(scenario.warnings.empty()) << scenario.warnings.front();
  const TrajectoryResult result = runTrajectory(scenario);
  ASSERT_FALSE(result.failed) << result.message;
  EXPECT_TRUE(result.reachedTarget) << result.message;
  expectPrintedEntries(result.finalPosture(), example.finalPosture);
  expectPrintedEntries(result.last().x, example.target);
}

INSTANTIATE_TEST_SUITE_P(
    ScenarioBook, ScenarioExamples,
    ::testing::Values(BookExample{"example-2.6", {0.2830, 0.2040, 0.0979}, {1.25, 0.25}},
                      BookExample{"example-2.7", {0.2962, 0.0887, 0.3353}, {1.25, 0.25}},
                      BookExample{"example-2.8", {0.3116, 0.0193, 0.4821}, {1.25, 0.25}},
                      BookExample{"example-2.9", {0.1841, 0.3668, -0.4254}, {1.15, 0.15}}),
    [](const auto& info) {
      std::string name = info.param.name;
      std::replace_if(
          name.begin(), name.end(),
          [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
      return name;
    });

}  // namespace
}  // namespace redlab
