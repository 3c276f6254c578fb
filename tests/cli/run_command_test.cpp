// `run`: the book's final postures through --json, the text summary, the CSV file, and what a
// run that misses its target or whose method fails reports.

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/run_text_report.h"
#include "cli_runner.h"
#include "redlab/scenario/scenario.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

nlohmann::json runJson(const std::vector<std::string>& args) {
  const CliRun run = runCliArgs(args);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  EXPECT_FALSE(mentionsNan(run.out)) << run.out;
  return nlohmann::json::parse(run.out);
}

void expectPosture(const nlohmann::json& q, const std::vector<double>& book) {
  ASSERT_EQ(q.size(), book.size());
  for (std::size_t i = 0; i < book.size(); ++i)
    EXPECT_NEAR(q[i].get<double>(), book[i], 5e-5) << "q" << i + 1;
}

std::vector<std::string> readLines(const std::string& path) {
  std::ifstream file(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(file, line);)
    lines.push_back(line);
  return lines;
}

std::vector<std::string> splitFields(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  for (std::string field; std::getline(stream, field, ',');)
    fields.push_back(field);
  if (!line.empty() && line.back() == ',')
    fields.emplace_back();  // getline drops a trailing empty field
  return fields;
}

TEST(RunCommand, HelpListsTheOptionsAndExitCodes) {
  const CliRun run = runCliLine("run --help");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  for (const char* part : {"scenario", "--json", "--csv", "--integrator", "--steps",
                           "capsule links 0.02 m thick", "Exit codes: 0 ok"})
    EXPECT_NE(run.out.find(part), std::string::npos) << part << "\n" << run.out;
  const CliRun examples = runCliLine("examples --help");
  EXPECT_EQ(examples.exitCode, 0) << examples.err;
  EXPECT_NE(examples.out.find("--json"), std::string::npos) << examples.out;
}

// Example 2.6 (Eq. 2.73) and Example 2.9 (Eq. 2.122) as the book prints them.
TEST(RunCommand, JsonGivesTheBooksFinalPostures) {
  const nlohmann::json ex26 = runJson({"run", "example-2.6", "--json"});
  expectPosture(ex26["q_final"], {0.2830, 0.2040, 0.0979});
  const nlohmann::json ex29 = runJson({"run", "example-2.9", "--json"});
  expectPosture(ex29["q_final"], {0.1841, 0.3668, -0.4254});
}

TEST(RunCommand, JsonHasTheRunAndTheCollisionVerdict) {
  const nlohmann::json report = runJson({"run", "example-2.9", "--json"});
  for (const char* key : {"q_final", "x_final", "steps", "collisions", "min_clearance", "reached",
                          "residual", "target", "touches", "warnings", "message"})
    EXPECT_TRUE(report.contains(key)) << key;
  EXPECT_EQ(report["steps"], 1001);
  EXPECT_TRUE(report["reached"].get<bool>());
  const std::vector<double> target = report["target"].get<std::vector<double>>();
  const std::vector<double> reached = report["x_final"].get<std::vector<double>>();
  ASSERT_EQ(target.size(), 2u);
  EXPECT_NEAR(std::hypot(reached[0] - target[0], reached[1] - target[1]),
              report["residual"].get<double>(), 1e-12);
  EXPECT_LE(report["residual"].get<double>(), 1e-4);

  // The avoidance task holds link 2 about 1 mm inside its surface of influence: steps inside
  // the SOI, but no contact with the obstacle's body (r_o - 0.02 m = 0.13 m), which the 1 cm
  // half thickness of the capsule misses by about 9 mm.
  EXPECT_EQ(report["collisions"], 0);
  EXPECT_TRUE(report["touches"].empty());
  const int soiSteps = report["soi_steps"].get<int>();
  EXPECT_GT(soiSteps, 600);
  EXPECT_LT(soiSteps, 1001);
  EXPECT_GT(report["min_clearance"].get<double>(), 0.009);
  EXPECT_LT(report["min_clearance"].get<double>(), 0.01);
  EXPECT_GT(report["active_task_steps"]["obstacles"].get<int>(), 0);
  EXPECT_EQ(report["collision_check"]["link_thickness"].get<double>(), 0.02);
  EXPECT_EQ(report["collision_check"]["obstacle_disc"], "body");
  ASSERT_EQ(report["collision_check"]["obstacle_radii"].size(), 1u);
  EXPECT_DOUBLE_EQ(report["collision_check"]["obstacle_radii"][0].get<double>(), 0.13);
}

// Example 2.9 with its scene changed as a student would, written to a file of its own.
std::string writeExample2_9(const TempDirectory& directory, const std::string& name,
                            void (*change)(Scenario&)) {
  Scenario scenario = loadScenarioFile(findScenario("example-2.9"));
  scenario.name = name;
  change(scenario);
  rebuildScenarioProblem(scenario);
  return directory.write(name + ".json", toJson(scenario));
}

// The same scene without the avoidance task: configuration control drives link 2 into the
// obstacle's body, and every step with a contact is a step inside the SOI.
TEST(RunCommand, Example2_9WithoutAvoidanceTouchesTheBody) {
  const TempDirectory directory;
  const std::string file =
      writeExample2_9(directory, "no-avoidance", [](Scenario& s) { s.tasks.clear(); });
  const nlohmann::json report = runJson({"run", file, "--json"});
  const int collisions = report["collisions"].get<int>();
  EXPECT_GT(collisions, 100);
  EXPECT_GE(report["soi_steps"].get<int>(), collisions);
  ASSERT_FALSE(report["touches"].empty());
  EXPECT_EQ(report["touches"][0]["link"], 2);
  EXPECT_EQ(report["touches"][0]["obstacle"], 1);
  EXPECT_EQ(report["min_clearance"].get<double>(), 0.0);

  const CliRun text = runCliArgs({"run", file});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  const std::string contacts = "Body contacts:   " + std::to_string(collisions) +
                               " of 1001 steps with a link touching an obstacle's body";
  EXPECT_NE(text.out.find(contacts), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("First touches:   link 2 / obstacle 1"), std::string::npos) << text.out;
}

// A body_radius in the file is the body the check uses: a body that fills all but 1 mm of
// the SOI is touched where the default body is not.
TEST(RunCommand, TheFilesBodyRadiusIsTheBodyChecked) {
  const TempDirectory directory;
  const std::string file = writeExample2_9(directory, "big-body",
                                           [](Scenario& s) { s.obstacles[0].bodyRadius = 0.149; });
  const nlohmann::json report = runJson({"run", file, "--json"});
  EXPECT_DOUBLE_EQ(report["collision_check"]["obstacle_radii"][0].get<double>(), 0.149);
  EXPECT_GT(report["collisions"].get<int>(), 0);
  const nlohmann::json book = runJson({"run", "example-2.9", "--json"});
  EXPECT_EQ(report["soi_steps"], book["soi_steps"]) << "the SOI is the same";
  const CliRun text = runCliArgs({"run", file});
  EXPECT_NE(text.out.find("obstacle 1: 0.149 m, its body_radius"), std::string::npos) << text.out;
}

// Problem 2.7's description says the task never switches on because link 2 stays outside
// the surface of influence; the report says the same.
TEST(RunCommand, Problem2_7AgreesWithItsDescription) {
  const nlohmann::json report = runJson({"run", "problem-2.7", "--json"});
  EXPECT_EQ(report["collisions"], 0);
  EXPECT_EQ(report["soi_steps"], 0);
  EXPECT_EQ(report["active_task_steps"]["obstacles"], 0);
  const Scenario scenario = loadScenarioFile(findScenario("problem-2.7"));
  EXPECT_NE(scenario.description.find("never switches on"), std::string::npos);
  EXPECT_NE(scenario.description.find("no link touches"), std::string::npos)
      << scenario.description;
}

TEST(RunCommand, WithoutObstaclesThereIsNoClearance) {
  const nlohmann::json report = runJson({"run", "example-2.6", "--json"});
  EXPECT_EQ(report["collisions"], 0);
  EXPECT_EQ(report["soi_steps"], 0);
  EXPECT_TRUE(report["min_clearance"].is_null());
  EXPECT_TRUE(report["touches"].empty());
}

TEST(RunCommand, TextSummaryNamesEveryPart) {
  const CliRun run = runCliLine("run example-2.9");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const char* part :
       {"Example 2.9", "Method:", "config", "Steps:           1001", "Final q:", "q1 = 0.1841 m",
        "q2 = 0.3668 rad", "q3 = -0.4254 rad", "Final x:", "Target:", "x1 = 1.1500 m",
        "Residual:", "Reached:         yes", "obstacles in", "Warnings:        none"})
    EXPECT_NE(run.out.find(part), std::string::npos) << part << "\n" << run.out;
  // Contacts with the body, and steps inside the surface of influence, each said in words.
  for (const char* part : {
           "Box2D, capsule links 0.02 m thick against each obstacle's body",
           "(obstacle 1: 0.13 m, by default from r_o = 0.15 m)",
           "Body contacts:   0 of 1001 steps with a link touching an obstacle's body",
           "Min clearance:   0.009",
           "m between a link and a body at step",
           "Inside the SOI:  ",
           " of 1001 steps with a link inside a surface of influence r_o",
       })
    EXPECT_NE(run.out.find(part), std::string::npos) << part << "\n" << run.out;
  EXPECT_EQ(run.out.find("First touches"), std::string::npos) << run.out;
  EXPECT_FALSE(mentionsNan(run.out));
}

TEST(RunCommand, CsvHasAHeaderAndOneRowPerStep) {
  const TempDirectory directory;
  const std::string csv = directory.file("run.csv");
  const nlohmann::json report = runJson({"run", "example-2.9", "--json", "--csv", csv});
  const std::vector<std::string> lines = readLines(csv);
  ASSERT_EQ(lines.size(), 1u + 1001u);
  EXPECT_EQ(lines[0],
            "t_s,q1_m,q2_rad,q3_rad,qdot1_m_s,qdot2_rad_s,qdot3_rad_s,x_m,y_m,xdot_m_s,ydot_m_s,"
            "planned_xdot_m_s,planned_ydot_m_s,path_deviation_m,active_tasks");
  const std::size_t columns = splitFields(lines[0]).size();
  int activeRows = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> fields = splitFields(lines[i]);
    ASSERT_EQ(fields.size(), columns) << "row " << i << ": " << lines[i];
    activeRows += fields.back() == "obstacles";
  }
  EXPECT_EQ(activeRows, report["active_task_steps"]["obstacles"].get<int>());
  EXPECT_FALSE(mentionsNan(lines.back()));

  // First row: t = 0 and the initial posture; last row: t = T and the JSON's final posture.
  const std::vector<std::string> first = splitFields(lines[1]);
  EXPECT_EQ(std::stod(first[0]), 0.0);
  EXPECT_EQ(std::stod(first[2]), 0.5);  // q2 of the file's initial posture
  const std::vector<std::string> last = splitFields(lines.back());
  EXPECT_DOUBLE_EQ(std::stod(last[0]), 10.0);
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(std::stod(last[1 + i]), report["q_final"][i].get<double>(), 1e-9);
}

// A compare file's variants must not be ignored without a word (as they once were). Each runs on
// the scene's plan, as in the app's compare mode, and is reported; its final posture is the
// core's run of the variant's problem.
TEST(RunCommand, ACompareFileRunsAndReportsEveryVariant) {
  const Scenario scenario = loadScenarioFile(findScenario("compare-pinv-dls"));
  ASSERT_EQ(scenario.variants.size(), 2u);

  const CliRun text = runCliLine("run compare-pinv-dls");
  EXPECT_EQ(text.exitCode, 0) << text.err;
  for (std::size_t i = 0; i < scenario.variants.size(); ++i) {
    const std::string heading =
        "Variant " + std::to_string(i + 1) + " of 2: " + scenario.variants[i].label;
    EXPECT_NE(text.out.find(heading), std::string::npos) << heading << "\n" << text.out;
  }
  EXPECT_NE(text.out.find("Compared (final error"), std::string::npos) << text.out;

  const nlohmann::json runs = runJson({"run", "compare-pinv-dls", "--json"});
  ASSERT_TRUE(runs.is_array()) << runs.dump();
  ASSERT_EQ(runs.size(), 3u);
  EXPECT_TRUE(runs[0]["variant"].is_null());
  EXPECT_EQ(runs[0]["method"], "pinv");
  for (std::size_t i = 0; i < scenario.variants.size(); ++i) {
    const nlohmann::json& report = runs[i + 1];
    EXPECT_EQ(report["variant"], scenario.variants[i].label);
    const TrajectoryResult alone = runTrajectory(variantProblem(scenario, scenario.variants[i]),
                                                 scenario.plan, scenario.obstacles);
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(report["q_final"][j].get<double>(), alone.finalPosture()[j], 1e-12);
    EXPECT_EQ(report["reached"], alone.reachedTarget);
  }
  // The damped variants keep the joint rates far below the pseudo-inverse's near the
  // singularity: the lesson of the file, now visible from the command line.
  EXPECT_NE(runs[1]["method"], runs[0]["method"]);
}

// A scene of many obstacles keeps the collision-check line short: one clause for obstacles
// that are alike, else the first five and a count.
TEST(RunCommand, TheCheckLineOfManyObstaclesStaysShort) {
  Obstacle small;
  small.radius = 0.1;
  const std::vector<Obstacle> alike(64, small);
  const std::string line = describeCheckOptions({}, alike);
  EXPECT_NE(line.find("(all 64: 0.08 m, by default from r_o = 0.1 m)"), std::string::npos) << line;
  std::vector<Obstacle> mixed = alike;
  mixed[3].bodyRadius = 0.05;
  const std::string listed = describeCheckOptions({}, mixed);
  EXPECT_NE(listed.find("obstacle 4: 0.05 m, its body_radius"), std::string::npos) << listed;
  EXPECT_NE(listed.find("and 59 more"), std::string::npos) << listed;
  EXPECT_LT(listed.size(), 400u);
}

TEST(RunCommand, StepsAndIntegratorReplaceTheFilesPlan) {
  const TempDirectory directory;
  const std::string csv = directory.file("short.csv");
  const nlohmann::json report = runJson(
      {"run", "example-2.6", "--json", "--steps", "250", "--integrator", "rk4", "--csv", csv});
  EXPECT_EQ(report["steps"], 251);
  EXPECT_EQ(report["integrator"], "rk4");
  EXPECT_EQ(readLines(csv).size(), 1u + 251u);
  // Example 2.6 ends within the book's 4 decimals with either integrator (docs/methods.md).
  expectPosture(report["q_final"], {0.2830, 0.2040, 0.0979});
}

// alpha < 1 decelerates too little for the planned path to close in N steps.
constexpr const char* kShortOfTarget = R"({
  "version": 1, "name": "short", "arm": "PRR", "initial_posture": [0, 0.5, 0.5],
  "target": [1.25, 0.25], "trajectory": {"deceleration": 0.5}, "method": {"name": "dls"}
})";

TEST(RunCommand, ARunThatMissesTheTargetSaysSoWithTheResidual) {
  const TempDirectory directory;
  const std::string file = directory.write("short.json", kShortOfTarget);
  const nlohmann::json report = runJson({"run", file, "--json"});
  EXPECT_FALSE(report["reached"].get<bool>());
  EXPECT_FALSE(report["failed"].get<bool>());
  const double residual = report["residual"].get<double>();
  EXPECT_GT(residual, 1e-4);
  EXPECT_NE(report["message"].get<std::string>().find("did not reach"), std::string::npos);
  // The scenario's own remark on alpha comes along.
  ASSERT_FALSE(report["warnings"].empty());
  EXPECT_NE(report["warnings"][0].get<std::string>().find("deceleration"), std::string::npos);

  const CliRun text = runCliArgs({"run", file});
  EXPECT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("Reached:         NO: the end-effector stopped"), std::string::npos)
      << text.out;
}

// Example 2.2 (b)'s singular posture: the full-row-rank form has no answer there.
constexpr const char* kRowRankAtSingularity = R"({
  "version": 1, "name": "singular", "arm": "PRR", "initial_posture": [0.25, 1.5707963267948966, 0],
  "target": [0.5, 0.5], "method": {"name": "rowrank"}
})";

TEST(RunCommand, AMethodFailureExitsWithThree) {
  const TempDirectory directory;
  const std::string file = directory.write("singular.json", kRowRankAtSingularity);
  const CliRun json = runCliArgs({"run", file, "--json"});
  EXPECT_EQ(json.exitCode, 3);
  const nlohmann::json report = nlohmann::json::parse(json.out);
  EXPECT_TRUE(report["failed"].get<bool>());
  EXPECT_NE(report["message"].get<std::string>().find("step 1"), std::string::npos);
  EXPECT_EQ(lineCount(json.err), 1) << json.err;
  EXPECT_FALSE(mentionsNan(json.out + json.err));
}

}  // namespace
}  // namespace redlab::cli::testing
