// Every kind of bad scenario input is rejected with a message that names the source and the
// field.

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

// A small valid document around a given "arm" value, for faults the base cannot express by a
// single substitution.
std::string withArm(const std::string& arm, const std::string& target = "[0.5, 0.5]") {
  return R"({"version": 1, "name": "small", "arm": )" + arm +
         R"(, "initial_posture": [0, 0, 0], "target": )" + target +
         R"(, "method": {"name": "dls"}})";
}

struct BadInput {
  const char* label;
  std::string text;
  const char* field;  // the path the error must name
};

std::vector<BadInput> badInputs() {
  return {
      // Missing required fields.
      {"missing version", edited("\"version\": 1,", ""), "version"},
      {"missing name", edited("\"name\": \"base\",", ""), "name"},
      {"missing posture", edited("\"initial_posture\": [0.1, 0.2, 0.0],", ""), "initial_posture"},
      {"missing arm", R"({"version": 1, "name": "a", "target": [1, 0], "method": {"name": "dls"}})",
       "arm"},
      {"misspelt arm", edited("\"arm\": {\"name\": \"RRP\",", "\"arms\": {\"name\": \"RRP\","),
       "arms"},
      {"missing length", edited("{\"type\": \"R\", \"length\": 1.0}", "{\"type\": \"R\"}"),
       "arm.joints[0].length"},
      {"missing joint type", edited("{\"type\": \"R\", \"length\": 0.5}", "{\"length\": 0.5}"),
       "arm.joints[1].type"},
      {"missing method name", edited("\"name\": \"config\", ", ""), "method.name"},
      {"missing target", edited("\"target\": [1.5, 0.5],", ""), "target"},
      {"missing cost range", edited("\"range\": [1, 1, 0.6], ", ""), "cost.range"},
      {"missing obstacle radius", edited("\"radius\": 0.1, ", ""), "obstacles[0].radius"},
      // Version.
      {"version too new", edited("\"version\": 1", "\"version\": 3"), "version"},
      {"version zero", edited("\"version\": 1", "\"version\": 0"), "version"},
      {"version fraction", edited("\"version\": 1", "\"version\": 1.5"), "version"},
      // Unknown fields.
      {"unknown top-level field", edited("\"title\"", "\"titel\""), "titel"},
      {"unknown trajectory field", edited("\"intervals\"", "\"interval\""), "trajectory.interval"},
      {"unknown limits field", edited("\"buffer\"", "\"tau\""), "arm.joints[2].limits.tau"},
      {"field of another task type",
       edited("{\"type\": \"obstacles\", \"weight\"", "{\"type\": \"obstacles\", \"w0\""),
       "tasks[1].w0"},
      {"p for the quadratic cost", edited("\"type\": \"p_norm\"", "\"type\": \"quadratic\""),
       "cost.p"},
      {"duplicate key", edited("\"period\": 10,", "\"period\": 10, \"period\": 20,"),
       "trajectory.period"},
      // Wrong types.
      {"document is an array", "[1, 2, 3]", ""},
      {"period is a string", edited("\"period\": 10", "\"period\": \"10\""), "trajectory.period"},
      {"arm is a number", withArm("5"), "arm"},
      {"joints is an object", withArm(R"({"joints": {"type": "R", "length": 1}})"), "arm.joints"},
      {"no joints", withArm(R"({"joints": []})"), "arm.joints"},
      {"posture entry is a string", edited("[0.1, 0.2, 0.0]", "[0.1, \"0.2\", 0.0]"),
       "initial_posture[1]"},
      {"name is a number", edited("\"name\": \"base\"", "\"name\": 7"), "name"},
      {"bad name characters", edited("\"name\": \"base\"", "\"name\": \"my scenario\""), "name"},
      // Vectors of the wrong length.
      {"short posture", edited("[0.1, 0.2, 0.0]", "[0.1, 0.2]"), "initial_posture"},
      {"long target", edited("[1.5, 0.5]", "[1.5, 0.5, 0]"), "target"},
      {"main weights too long", edited("\"main_weights\": [1, 1]", "\"main_weights\": [1, 1, 1]"),
       "method.main_weights"},
      {"damping weights short", edited("[0.1, 0.1, 0.1]", "[0.1, 0.1]"), "method.damping_weights"},
      {"cost centre long", edited("\"centre\": [0, 0, 0]", "\"centre\": [0, 0, 0, 0]"),
       "cost.centre"},
      {"obstacle centre 3-D", edited("\"centre\": [1.2, 0.8]", "\"centre\": [1.2, 0.8, 0]"),
       "obstacles[0].centre"},
      // Numbers out of range or not finite.
      {"overflowing number", edited("\"radius\": 0.1", "\"radius\": 1e999"), "obstacles[0].radius"},
      {"overflowing vector entry", edited("[1.5, 0.5]", "[1.5, -1e400]"), "target[1]"},
      {"magnitude above 1e12", edited("\"radius\": 0.1", "\"radius\": 1e13"),
       "obstacles[0].radius"},
      {"huge weight", edited("\"w0\": 50", "\"w0\": -1e300"), "tasks[0].w0"},
      {"period too short to divide by", edited("\"period\": 10", "\"period\": 1e-9"),
       "trajectory.period"},
      {"range too small to divide by",
       edited("\"range\": [1, 1, 0.6]", "\"range\": [1, 1e-300, 0.6]"), "cost.range[1]"},
      {"negative radius", edited("\"radius\": 0.1", "\"radius\": -0.1"), "obstacles[0].radius"},
      {"zero radius", edited("\"radius\": 0.1", "\"radius\": 0"), "obstacles[0].radius"},
      {"negative length", edited("\"length\": 0.5}", "\"length\": -0.5}"), "arm.joints[1].length"},
      {"lower above upper",
       edited("\"lower\": -0.3, \"upper\": 0.3", "\"lower\": 0.3, \"upper\": -0.3"),
       "arm.joints[2].limits.lower"},
      {"limits without sides", edited("\"lower\": -0.3, \"upper\": 0.3, ", ""),
       "arm.joints[2].limits"},
      {"zero intervals", edited("\"intervals\": 100", "\"intervals\": 0"), "trajectory.intervals"},
      {"negative intervals", edited("\"intervals\": 100", "\"intervals\": -5"),
       "trajectory.intervals"},
      {"too many intervals", edited("\"intervals\": 100", "\"intervals\": 100000000"),
       "trajectory.intervals"},
      {"huge intervals", edited("\"intervals\": 100", "\"intervals\": 1e300"),
       "trajectory.intervals"},
      {"fractional intervals", edited("\"intervals\": 100", "\"intervals\": 10.5"),
       "trajectory.intervals"},
      {"zero period", edited("\"period\": 10", "\"period\": 0"), "trajectory.period"},
      {"negative period", edited("\"period\": 10", "\"period\": -1"), "trajectory.period"},
      {"zero deceleration", edited("\"deceleration\": 2", "\"deceleration\": 0"),
       "trajectory.deceleration"},
      {"negative lambda", edited("\"lambda\": 0.1", "\"lambda\": -0.1"), "method.lambda"},
      {"zero main weight", edited("\"main_weights\": [1, 1]", "\"main_weights\": [1, 0]"),
       "method.main_weights[1]"},
      {"zero range", edited("\"range\": [1, 1, 0.6]", "\"range\": [1, 1, 0]"), "cost.range[2]"},
      {"negative gain", edited("\"gain\": [0, 0, 1]", "\"gain\": [0, -1, 1]"), "cost.gain[1]"},
      {"p below one", edited("\"p\": 6", "\"p\": 0.5"), "cost.p"},
      {"p too large", edited("\"p\": 6", "\"p\": 1000"), "cost.p"},
      {"zero w0", edited("\"w0\": 50", "\"w0\": 0"), "tasks[0].w0"},
      // Unknown names.
      {"unknown method", edited("\"name\": \"config\"", "\"name\": \"jacobian\""), "method.name"},
      {"unknown task", edited("\"type\": \"joint_limits\"", "\"type\": \"joint_limit\""),
       "tasks[0].type"},
      {"unknown cost", edited("\"type\": \"p_norm\"", "\"type\": \"infinity\""), "cost.type"},
      {"unknown integrator", edited("\"euler\"", "\"heun\""), "trajectory.integrator"},
      {"unknown critical point rule", edited("\"clamp\"", "\"segment\""),
       "tasks[1].critical_point"},
      {"unknown joint type",
       edited("{\"type\": \"R\", \"length\": 1.0}", "{\"type\": \"revolute\", \"length\": 1.0}"),
       "arm.joints[0].type"},
      {"unknown preset", withArm("\"RPR\""), "arm"},
      {"unknown task space", edited("\"position\"", "\"velocity\""), "task_space"},
      // Targets no posture reaches: 1 + 0.5 + max(|0.5 - 0.3|, |0.5 + 0.3|) = 2.3 m.
      {"target beyond reach", edited("[1.5, 0.5]", "[2.3, 0.1]"), "target"},
      {"target inside a revolute arm's hole",
       withArm(R"({"joints": [{"type": "R", "length": 1}, {"type": "R", "length": 0.5},
                             {"type": "R", "length": 0.2}]})",
               "[0.1, 0]"),  // |x| >= 2 * 1 - 1.7 = 0.3
       "target"},
      // Method and tasks that do not fit together; obstacles that do not fit the arm.
      {"augmented with 6 task rows", edited("\"name\": \"config\"", "\"name\": \"augmented\""),
       "tasks"},
      {"obstacles task without obstacles",
       edited(",\n  \"obstacles\": [{\"centre\": [1.2, 0.8], \"radius\": 0.1, \"velocity\": [0, "
              "0], \"links\": [2, 3]}]",
              ""),
       "tasks[1]"},
      {"link number too high", edited("\"links\": [2, 3]", "\"links\": [2, 4]"),
       "obstacles[0].links[1]"},
      {"link number zero (links are 1-based)", edited("\"links\": [2, 3]", "\"links\": [0, 3]"),
       "obstacles[0].links[0]"},
      {"link listed twice", edited("\"links\": [2, 3]", "\"links\": [2, 2]"),
       "obstacles[0].links[1]"},
      {"empty link list", edited("\"links\": [2, 3]", "\"links\": []"), "obstacles[0].links"},
      // The obstacle's body: a disc inside its surface of influence.
      {"zero body radius", edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": 0, "),
       "obstacles[0].body_radius"},
      {"negative body radius",
       edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": -0.05, "),
       "obstacles[0].body_radius"},
      {"body larger than its surface of influence",
       edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": 0.12, "),
       "obstacles[0].body_radius"},
      {"infinite body radius",
       edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": 1e999, "),
       "obstacles[0].body_radius"},
      {"body radius as text",
       edited("\"radius\": 0.1, ", "\"radius\": 0.1, \"body_radius\": \"0.05\", "),
       "obstacles[0].body_radius"},
      // Compare mode has four ghost styles.
      {"five compare variants",
       edited("\"task_space\": \"position\",",
              "\"task_space\": \"position\", \"compare\": ["
              "{\"method\": {\"name\": \"dls\"}}, {\"method\": {\"name\": \"pinv\"}}, "
              "{\"method\": {\"name\": \"rowrank\"}}, {\"method\": {\"name\": \"config\"}}, "
              "{\"method\": {\"name\": \"nullspace\"}}],"),
       "compare"},
  };
}

TEST(ScenarioErrors, EveryBadInputNamesTheSourceAndTheField) {
  for (const BadInput& bad : badInputs()) {
    SCOPED_TRACE(bad.label);
    try {
      parseScenario(bad.text, "cases/bad.json");
      ADD_FAILURE() << "accepted";
    } catch (const ScenarioError& error) {
      const std::string message = error.what();
      EXPECT_EQ(error.field(), bad.field) << message;
      EXPECT_EQ(error.source(), "cases/bad.json");
      EXPECT_EQ(message.rfind("cases/bad.json", 0), 0u) << message;
      EXPECT_NE(message.find(bad.field), std::string::npos) << message;
      EXPECT_FALSE(error.problem().empty());
    }
  }
}

TEST(ScenarioErrors, AugmentedMethodAcceptsExactlyTheRedundantRows) {
  // n - m = 1 for the RRP arm in the plane: one orientation row fits.
  std::string text = edited(
      "[{\"type\": \"joint_limits\", \"w0\": 50}, {\"type\": \"obstacles\", \"weight\": 1000, "
      "\"critical_point\": \"clamp\"}]",
      "[{\"type\": \"orientation\", \"rate\": 0.1}]");
  const std::string config = "\"name\": \"config\"";
  text.replace(text.find(config), config.size(), "\"name\": \"augmented\"");
  const Scenario scenario = parseScenario(text, "augmented.json");
  EXPECT_EQ(scenario.problem.settings.method, Method::Augmented);
  EXPECT_EQ(scenario.problem.tasks.size(), 1u);
}

TEST(ScenarioErrors, SyntaxErrorGivesLineAndColumn) {
  const std::string text = "{\n  \"version\": 1,\n  \"name\": \"x\" \"title\": \"y\"\n}\n";
  try {
    parseScenario(text, "broken.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line(), 3);
    // The parser stops inside the unexpected "title" token (columns 15-21).
    EXPECT_GE(error.column(), 15);
    EXPECT_LE(error.column(), 21);
    EXPECT_EQ(std::string(error.what()).rfind("broken.json:3:", 0), 0u) << error.what();
    EXPECT_NE(std::string(error.what()).find("invalid JSON"), std::string::npos);
  }
}

TEST(ScenarioErrors, SyntaxErrorNamesTheFieldItIsIn) {
  try {
    parseScenario(edited("\"deceleration\": 2,", "\"deceleration\": 2,,"), "comma.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line(), 13);
    EXPECT_EQ(error.field(), "trajectory");
  }
  try {
    parseScenario("{\"version\": 1, \"target\": [1, 2e999]}", "inline.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.line(), 1);
    EXPECT_EQ(error.field(), "target[1]");
    EXPECT_NE(error.problem().find("too large"), std::string::npos);
  }
}

TEST(ScenarioErrors, EmptyAndTruncatedInputs) {
  for (const std::string& text :
       {std::string(), std::string("   "), std::string(kBase).substr(0, 200)}) {
    try {
      parseScenario(text, "short.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ScenarioError& error) {
      EXPECT_GE(error.line(), 1) << error.what();
    }
  }
}

// The method section's members come from the method catalogue; the message lists them as it
// always has, so that a file's author sees the same words.
TEST(ScenarioErrors, UnknownMethodFieldListsTheCatalogueFields) {
  try {
    parseScenario(edited("\"lambda\": 0.1,", "\"gama_max\": 0.1,"), "typo.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_EQ(error.field(), "method.gama_max");
    EXPECT_EQ(error.problem(),
              "unknown field (did you mean \"gamma_max\"?); allowed here: name, lambda, "
              "null_space_lambda, rank_tolerance, main_weights, damping_weights, gamma_max, "
              "qdot_max");
  }
}

TEST(ScenarioErrors, UnknownFieldSuggestsTheClosestName) {
  try {
    parseScenario(edited("\"deceleration\"", "\"decceleration\""), "typo.json");
    FAIL() << "accepted";
  } catch (const ScenarioError& error) {
    EXPECT_NE(std::string(error.what()).find("did you mean \"deceleration\"?"), std::string::npos)
        << error.what();
  }
}

}  // namespace
}  // namespace redlab
