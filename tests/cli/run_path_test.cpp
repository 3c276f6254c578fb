// `run` along a path: max_path_error, the circle's cycle_postures and cycle_drift in
// --json and in the text, the CSV's path_deviation_m, and the files and flags it refuses.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/scenario/scenario.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

nlohmann::json pathRunJson(const std::vector<std::string>& args) {
  const CliRun run = runCliArgs(args);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_FALSE(mentionsNan(run.out)) << run.out;
  return nlohmann::json::parse(run.out);
}

double reportDistance(const nlohmann::json& a, const Eigen::VectorXd& b) {
  double sum = 0.0;
  for (Eigen::Index i = 0; i < b.size(); ++i)
    sum += std::pow(a[static_cast<std::size_t>(i)].get<double>() - b[i], 2);
  return std::sqrt(sum);
}

TEST(RunPath, ACircleReportsOnePostureAndOneDriftPerCycle) {
  const Scenario scene = loadScenarioFile(findScenario("cyclic-repeatability"));
  const int cycles = scene.plan.path.cycles;
  const int n = scene.problem.model.dof();
  const Eigen::Vector2d start =
      forwardKinematics(scene.problem.model, scene.plan.initialPosture, TaskSpace::Position)
          .head<2>();
  const nlohmann::json runs = pathRunJson({"run", "cyclic-repeatability", "--json"});
  ASSERT_TRUE(runs.is_array());
  ASSERT_EQ(runs.size(), scene.variants.size() + 1);
  for (const nlohmann::json& run : runs) {
    SCOPED_TRACE(run["variant"].dump());
    EXPECT_EQ(run["path"], "circle");
    EXPECT_GT(run["max_path_error"].get<double>(), 0.0);
    EXPECT_LT(run["max_path_error"].get<double>(), 1e-3);
    // The circle ends where it started: the report's target is x_1.
    EXPECT_LT(reportDistance(run["target"], start), 1e-12);
    const nlohmann::json& postures = run["cycle_postures"];
    const nlohmann::json& drift = run["cycle_drift"];
    ASSERT_EQ(postures.size(), static_cast<std::size_t>(cycles));
    ASSERT_EQ(drift.size(), static_cast<std::size_t>(cycles));
    for (int c = 0; c < cycles; ++c) {
      ASSERT_EQ(postures[c].size(), static_cast<std::size_t>(n));
      EXPECT_NEAR(drift[c].get<double>(), reportDistance(postures[c], scene.plan.initialPosture),
                  1e-15);
    }
    // The last cycle ends at step N + 1, the final posture.
    EXPECT_EQ(postures.back(), run["q_final"]);
  }
  // The scene's pseudo-inverse drifts more every cycle; the held joint does not let it.
  const nlohmann::json& pinv = runs[0]["cycle_drift"];
  const nlohmann::json& held = runs[1]["cycle_drift"];
  EXPECT_GT(pinv.back().get<double>(), 2.0 * pinv.front().get<double>());
  EXPECT_NEAR(held.back().get<double>(), held.front().get<double>(),
              0.01 * held.front().get<double>());
  EXPECT_LT(held.back().get<double>(), 0.01 * pinv.back().get<double>());
}

TEST(RunPath, TheTextReportPrintsThePathAndTheDrift) {
  const CliRun run = runCliLine("run cyclic-repeatability --steps 500");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const char* part : {"Path:            circle around (0.57, 1.12) m, 5 cycles ccw",
                           "K_p = 10 1/s", "Max path error:", "cycle 1: drift ", "cycle 5: drift ",
                           "(the path's end point)", "drift after cycle 5: "})
    EXPECT_NE(run.out.find(part), std::string::npos) << "missing '" << part << "' in\n" << run.out;
  EXPECT_EQ(run.out.find("alpha"), std::string::npos) << "alpha is not used along a path";
}

TEST(RunPath, ThePolylinesDeviationColumnIsTheDistanceFromXdAndPeaksAtMaxPathError) {
  const TempDirectory directory;
  const std::string csv = directory.file("path.csv");
  const nlohmann::json report = pathRunJson({"run", "draw-a-path", "--json", "--csv", csv});
  EXPECT_EQ(report["path"], "polyline");
  EXPECT_FALSE(report.contains("cycle_drift"));
  EXPECT_TRUE(report["reached"].get<bool>());
  const Scenario scene = loadScenarioFile(findScenario("draw-a-path"));
  EXPECT_LT(reportDistance(report["target"], Eigen::VectorXd(scene.plan.path.points.back())),
            1e-15);

  std::ifstream file(csv);
  std::string line;
  std::getline(file, line);
  std::vector<std::string> header;
  std::stringstream names(line);
  for (std::string name; std::getline(names, name, ',');)
    header.push_back(name);
  const auto column = static_cast<std::size_t>(
      std::find(header.begin(), header.end(), "path_deviation_m") - header.begin());
  ASSERT_LT(column, header.size());
  double largest = 0.0;
  int rows = 0;
  while (std::getline(file, line)) {
    std::stringstream cells(line);
    std::string cell;
    for (std::size_t i = 0; i <= column; ++i)
      std::getline(cells, cell, ',');
    largest = std::max(largest, std::stod(cell));
    ++rows;
  }
  EXPECT_EQ(rows, scene.plan.intervals + 1);
  // The CSV prints 12 significant digits.
  EXPECT_NEAR(largest, report["max_path_error"].get<double>(), 1e-11 * largest);
}

TEST(RunPath, ALineReportsNoPathFigures) {
  const nlohmann::json report = pathRunJson({"run", "example-2.6", "--json"});
  for (const char* key : {"path", "max_path_error", "cycle_postures", "cycle_drift"})
    EXPECT_FALSE(report.contains(key)) << key;
}

void expectPathInputRefused(const std::vector<std::string>& args, const std::string& part) {
  const CliRun run = runCliArgs(args);
  EXPECT_EQ(run.exitCode, 2) << run.out << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  EXPECT_EQ(lineCount(run.err), 1) << run.err;
  EXPECT_LT(run.err.size(), 300u) << run.err;
  EXPECT_NE(run.err.find(part), std::string::npos) << "missing '" << part << "' in " << run.err;
}

TEST(RunPath, BadPathsAndStepsExitWithTwoNamingTheField) {
  const TempDirectory directory;
  const std::string head = R"({"version": 1, "name": "bad", "arm": "PRR",
    "initial_posture": [0, 0.5, 0.5], "method": {"name": "pinv"}, )";
  const std::pair<const char*, const char*> cases[] = {
      {R"("path": {"type": "polyline", "points": []}})", "path.points"},
      {R"("path": {"type": "circle", "centre": [0.1, 0.1], "cycles": 0}})", "path.cycles"},
      {R"("path": {"type": "circle", "centre": [0.1, 0.1], "cycles": 2.5}})", "path.cycles"},
      {R"("path": {"type": "circle", "centre": [0.1, 0.1], "cycles": 3}})", "trajectory.intervals"},
      {R"("path": {"type": "circle", "centre": [0.1, 0.1]}, "trajectory": {"path_gain": 0}})",
       "trajectory.path_gain"},
      {R"("task_space": "pose", "path": {"type": "circle", "centre": [0.1, 0.1]}})", "path"},
  };
  int index = 0;
  for (const auto& [tail, field] : cases) {
    SCOPED_TRACE(tail);
    const std::string file =
        directory.write("bad" + std::to_string(index++) + ".json", head + tail);
    expectPathInputRefused({"run", file}, std::string(field) + ": ");
  }
  // A circle around the start itself has no radius.
  const Scenario prr = parseScenario(head + R"("target": [1, 0.5]})", "<prr>");
  const Eigen::Vector2d start =
      forwardKinematics(prr.problem.model, prr.plan.initialPosture, TaskSpace::Position).head<2>();
  std::ostringstream zero;
  zero.precision(17);
  zero << head << R"("path": {"type": "circle", "centre": [)" << start.x() << ", " << start.y()
       << "]}}";
  expectPathInputRefused({"run", directory.write("zero.json", zero.str())}, "path.centre: ");
  // --steps must keep N a multiple of K.
  expectPathInputRefused({"run", "cyclic-repeatability", "--steps", "1001"}, "--steps");
}

}  // namespace
}  // namespace redlab::cli::testing
