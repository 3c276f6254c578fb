// `run --json` of a closed polyline (its last point back on x_1): one cycle, reported as a
// circle of one cycle reports it, with cycle_postures = [q(T)] and cycle_drift = [|q(T) - q_1|].

#include <gtest/gtest.h>

#include <string>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/scenario/scenario.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

// draw-a-path with its polyline closed back onto x_1.
Scenario closedDrawAPath() {
  Scenario scene = loadScenarioFile(findScenario("draw-a-path"));
  const Eigen::Vector2d start =
      forwardKinematics(scene.problem.model, scene.plan.initialPosture, TaskSpace::Position)
          .head<2>();
  scene.plan.path.points.push_back(start);
  return parseScenario(toJson(scene), "closed-draw-a-path");
}

TEST(RunClosedPath, AClosedPolylineReportsItsDriftAsOneCycle) {
  const TempDirectory directory;
  const Scenario scene = closedDrawAPath();
  const std::string file = directory.write("closed.json", toJson(scene));
  const CliRun run = runCliArgs({"run", file, "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["path"], "polyline");
  ASSERT_TRUE(report.contains("cycle_postures")) << run.out;
  ASSERT_TRUE(report.contains("cycle_drift")) << run.out;
  ASSERT_EQ(report["cycle_postures"].size(), 1u);
  ASSERT_EQ(report["cycle_drift"].size(), 1u);
  // The one cycle ends at step N + 1, the final posture, and its drift is |q(T) - q_1|.
  EXPECT_EQ(report["cycle_postures"][0], report["q_final"]);
  double squares = 0.0;
  for (std::size_t i = 0; i < report["q_final"].size(); ++i)
    squares += std::pow(report["q_final"][i].get<double>() - scene.plan.initialPosture[i], 2);
  EXPECT_NEAR(report["cycle_drift"][0].get<double>(), std::sqrt(squares), 1e-15);
  EXPECT_GT(report["cycle_drift"][0].get<double>(), 0.0) << "the pseudo-inverse does not return";
}

TEST(RunClosedPath, AnOpenPolylineReportsNoCycle) {
  const CliRun run = runCliArgs({"run", "draw-a-path", "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_FALSE(report.contains("cycle_postures"));
  EXPECT_FALSE(report.contains("cycle_drift"));
}

}  // namespace
}  // namespace redlab::cli::testing
