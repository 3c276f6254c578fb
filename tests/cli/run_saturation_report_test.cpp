// `run` with sns: the task scale and the saturated joints in --json, in the text report and in
// the CSV, checked against the core's own solve of each step, and absent for the other methods.

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/motion/trajectory.h"
#include "redlab/scenario/scenario.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

// The scene where sns meets its bound |q-dot_i| <= 0.4 (its first run); dls and pinv follow.
const char* const kSaturatingScene = "compare-sns-dls";

struct StepFigures {
  double minScale{1.0};
  int scaledSteps{0};
  std::map<int, int> saturated;  // 1-based joint -> steps
  int steps{0};
};

// Each step of the scene's sns run solved again from its recorded posture and planned x-dot,
// with a resolver of its own: what the report must say, found without the report's code.
StepFigures resolvedAgain(const std::string& name) {
  const Scenario scenario = loadScenarioFile(findScenario(name));
  const RedundancyProblem& problem = scenario.problem;
  const TrajectoryResult run = runTrajectory(problem, scenario.plan, scenario.obstacles);
  EXPECT_FALSE(run.failed) << run.message;
  const double dt = scenario.plan.period / scenario.plan.intervals;
  VelocityResolver resolver(problem.settings);
  StepFigures figures;
  figures.steps = run.size();
  for (int k = 0; k + 1 < run.size(); ++k) {
    const Eigen::VectorXd q = run.history.q().col(k);
    resolver.beginStep(problem.model, q, dt);
    const Resolution r = resolver.resolve(endEffectorJacobian(problem.model, q, problem.space),
                                          run.history.plannedVelocity().col(k));
    EXPECT_TRUE(r.ok()) << r.message;
    figures.minScale = std::min(figures.minScale, r.taskScale);
    figures.scaledSteps += r.taskScale < 1.0 ? 1 : 0;
    for (int joint : r.saturatedJoints)
      ++figures.saturated[joint + 1];
    // The history keeps the same figures for the step.
    EXPECT_EQ(run.history.taskScale(k), r.taskScale) << "step " << k + 1;
  }
  return figures;
}

nlohmann::json runReports(const std::string& name) {
  const CliRun run = runCliLine("run " + name + " --json");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_FALSE(mentionsNan(run.out)) << run.out;
  return nlohmann::json::parse(run.out);
}

TEST(RunSaturationReport, JsonGivesTheSmallestScaleAndEachSaturatedJoint) {
  const StepFigures expected = resolvedAgain(kSaturatingScene);
  ASSERT_LT(expected.minScale, 1.0) << "the scene must slow the task for this test to mean much";
  ASSERT_FALSE(expected.saturated.empty());

  const nlohmann::json reports = runReports(kSaturatingScene);
  ASSERT_TRUE(reports.is_array());
  const nlohmann::json& sns = reports.at(0);
  ASSERT_EQ(sns["method"], "sns");
  EXPECT_EQ(sns["steps"], expected.steps);
  EXPECT_DOUBLE_EQ(sns["min_task_scale"].get<double>(), expected.minScale);
  EXPECT_GE(sns["min_task_scale"].get<double>(), 0.0);
  EXPECT_EQ(sns["scaled_steps"], expected.scaledSteps);
  EXPECT_GT(sns["scaled_steps"].get<int>(), 0);
  EXPECT_LT(sns["scaled_steps"].get<int>(), expected.steps);

  const nlohmann::json& joints = sns["saturated_joints"];
  ASSERT_TRUE(joints.is_array());
  ASSERT_EQ(joints.size(), expected.saturated.size()) << joints;
  int previous = 0;
  for (const nlohmann::json& entry : joints) {
    const int joint = entry["joint"].get<int>();
    EXPECT_GT(joint, previous) << "ascending, each joint once";
    previous = joint;
    ASSERT_TRUE(expected.saturated.count(joint)) << "joint " << joint;
    EXPECT_EQ(entry["steps"], expected.saturated.at(joint)) << "joint " << joint;
    EXPECT_LE(entry["steps"].get<int>(), expected.steps);
  }
}

// The CSV's fields of each line, a trailing empty field kept.
std::vector<std::vector<std::string>> readCsv(const std::string& path) {
  std::ifstream file(path);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(file, line);) {
    std::vector<std::string> fields;
    std::stringstream stream(line);
    for (std::string field; std::getline(stream, field, ',');)
      fields.push_back(field);
    if (!line.empty() && line.back() == ',')
      fields.emplace_back();
    rows.push_back(std::move(fields));
  }
  return rows;
}

TEST(RunSaturationReport, CsvGivesEachStepsScaleAndSaturatedJoints) {
  const TempDirectory directory;
  const std::string path = directory.file("sns.csv");
  const CliRun run = runCliArgs({"run", kSaturatingScene, "--json", "--csv", path});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json sns = nlohmann::json::parse(run.out).at(0);
  ASSERT_EQ(sns["method"], "sns");
  const std::vector<std::vector<std::string>> rows = readCsv(path);
  ASSERT_EQ(rows.size(), 1u + sns["steps"].get<std::size_t>());
  const std::vector<std::string>& header = rows.front();
  ASSERT_GE(header.size(), 2u);
  EXPECT_EQ(header[header.size() - 3], "active_tasks");
  EXPECT_EQ(header[header.size() - 2], "task_scale");
  EXPECT_EQ(header.back(), "saturated_joints");

  double smallest = 1.0;
  int scaled = 0;
  std::map<int, int> saturated;  // 1-based joint -> rows
  for (std::size_t i = 1; i < rows.size(); ++i) {
    ASSERT_EQ(rows[i].size(), header.size()) << "row " << i;
    const double scale = std::stod(rows[i][header.size() - 2]);
    smallest = std::min(smallest, scale);
    scaled += scale < 1.0 ? 1 : 0;
    std::stringstream joints(rows[i].back());
    for (std::string joint; std::getline(joints, joint, '+');)
      ++saturated[std::stoi(joint)];
  }
  // The CSV's twelve digits against the report's full double.
  EXPECT_NEAR(smallest, sns["min_task_scale"].get<double>(), 1e-11);
  EXPECT_LT(smallest, 1.0);
  EXPECT_EQ(scaled, sns["scaled_steps"].get<int>());
  std::map<int, int> reported;
  for (const nlohmann::json& entry : sns["saturated_joints"])
    reported[entry["joint"].get<int>()] = entry["steps"].get<int>();
  EXPECT_FALSE(reported.empty());
  EXPECT_EQ(saturated, reported);
}

TEST(RunSaturationReport, OtherMethodsHaveNoSaturationFields) {
  const nlohmann::json reports = runReports(kSaturatingScene);
  ASSERT_GE(reports.size(), 2u);
  for (std::size_t i = 1; i < reports.size(); ++i) {
    SCOPED_TRACE(reports[i]["variant"].dump());
    EXPECT_NE(reports[i]["method"], "sns");
    for (const char* field : {"min_task_scale", "scaled_steps", "saturated_joints"})
      EXPECT_FALSE(reports[i].contains(field)) << field;
  }
  const CliRun single = runCliLine("run example-2.6 --json");
  ASSERT_EQ(single.exitCode, 0) << single.err;
  EXPECT_FALSE(nlohmann::json::parse(single.out).contains("min_task_scale"));
}

TEST(RunSaturationReport, TextReportPrintsTheScaleAndTheJoints) {
  const StepFigures expected = resolvedAgain(kSaturatingScene);
  const CliRun run = runCliLine(std::string("run ") + kSaturatingScene);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  // The scene's own report comes first, before "Variant 1 of 2".
  const std::string scene = run.out.substr(0, run.out.find("\nVariant 1"));
  EXPECT_NE(scene.find("Task scale:"), std::string::npos) << scene;
  EXPECT_NE(scene.find(std::to_string(expected.scaledSteps) + " of " +
                       std::to_string(expected.steps) + " steps slowed"),
            std::string::npos)
      << scene;
  for (const auto& [joint, steps] : expected.saturated)
    EXPECT_NE(scene.find("q" + std::to_string(joint) + " in " + std::to_string(steps) + " step"),
              std::string::npos)
        << "joint " << joint << "\n"
        << scene;
  const std::string variants = run.out.substr(scene.size());
  EXPECT_EQ(variants.find("Task scale:"), std::string::npos) << "dls and pinv have no scale";
}

}  // namespace
}  // namespace redlab::cli::testing
