// The groups of the Examples list: every shipped scenario lands in one of the four named
// groups, each group holds what its name says, and a scene of the user's own is "other".
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <string>

#include "redlab/scenario/scenario_group.h"
#include "shipped_scenarios.h"

namespace redlab {
namespace {

TEST(ScenarioGroup, EveryShippedScenarioLandsInANamedGroupAndEachGroupIsUsed) {
  std::map<ScenarioGroup, int> counts;
  for (const std::string& name : samples::kShippedScenarios) {
    SCOPED_TRACE(name);
    const Scenario scenario = samples::shipped(name);
    const ScenarioGroup group = scenarioGroup(scenario);
    EXPECT_NE(group, ScenarioGroup::Other);
    ++counts[group];
    // Each group holds what its heading promises.
    switch (group) {
      case ScenarioGroup::Examples:
        EXPECT_EQ(scenario.name.rfind("example-2.", 0), 0u);
        EXPECT_EQ(scenario.title.rfind("Example 2.", 0), 0u) << scenario.title;
        break;
      case ScenarioGroup::Problems:
        EXPECT_EQ(scenario.name.rfind("problem-2.", 0), 0u);
        EXPECT_EQ(scenario.title.rfind("Problem 2.", 0), 0u) << scenario.title;
        break;
      case ScenarioGroup::Compare:
        EXPECT_FALSE(scenario.variants.empty());
        EXPECT_EQ(scenario.plan.path.type, PathType::Line);
        break;
      case ScenarioGroup::Paths:
        EXPECT_NE(scenario.plan.path.type, PathType::Line);
        break;
      case ScenarioGroup::Other:
        break;
    }
  }
  for (ScenarioGroup group : {ScenarioGroup::Examples, ScenarioGroup::Problems,
                              ScenarioGroup::Compare, ScenarioGroup::Paths})
    EXPECT_GT(counts[group], 0) << scenarioGroupTitle(group);
}

TEST(ScenarioGroup, TheBooksNamesComeFirstThenAPathThenVariants) {
  Scenario scene = samples::shipped("cyclic-repeatability");
  ASSERT_FALSE(scene.variants.empty());
  ASSERT_NE(scene.plan.path.type, PathType::Line);
  EXPECT_EQ(scenarioGroup(scene), ScenarioGroup::Paths) << "a circle's drift is its question";
  scene.name = "example-2.10";
  EXPECT_EQ(scenarioGroup(scene), ScenarioGroup::Examples);
  Scenario own = samples::shipped("example-2.6");
  own.name = "my-scene";
  EXPECT_EQ(scenarioGroup(own), ScenarioGroup::Other);
  own.variants = samples::shipped("compare-pinv-dls").variants;
  EXPECT_EQ(scenarioGroup(own), ScenarioGroup::Compare);
}

TEST(ScenarioGroup, GroupsAreListedOnceInOrderWithDistinctTitles) {
  const std::vector<ScenarioGroup>& groups = scenarioGroups();
  ASSERT_EQ(groups.size(), 5u);
  EXPECT_EQ(groups.front(), ScenarioGroup::Examples);
  EXPECT_EQ(groups.back(), ScenarioGroup::Other);
  std::set<std::string> titles;
  for (ScenarioGroup group : groups)
    titles.insert(scenarioGroupTitle(group));
  EXPECT_EQ(titles.size(), groups.size());
}

}  // namespace
}  // namespace redlab
