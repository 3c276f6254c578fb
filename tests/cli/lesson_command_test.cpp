// `redundancy-cli lesson`: every step with its state and figures, as text and JSON, and the
// refusals of a name not found and a scene without a lesson.

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/kinematics/kinematics.h"
#include "redlab/scenario/scenario.h"
#include "temp_directory.h"

namespace redlab::cli {
namespace {

using testing::runCliArgs;
using testing::TempDirectory;

// Example 2.2's arm (pinv) with a velocity section, and a lesson of a rates step, a trajectory
// step with another method at t = 4 s and a live step.
const char* const kLessonScene = R"({
  "version": 2,
  "name": "cli-lesson",
  "title": "A lesson for the CLI",
  "arm": "PRR",
  "initial_posture": [0.25, 0.2617993877991494, 1.0471975511965976],
  "target": [0.8623724356957946, 0.6123724356957945],
  "trajectory": {"period": 8, "intervals": 80},
  "velocity": {"task_rate": [0.5, 0]},
  "method": {"name": "pinv"},
  "lesson": {"steps": [
    {"title": "Rates", "text": "Least norm.", "highlight": [{"joint": 2}, {"target": true}],
     "watch": "The arrows."},
    {"title": "Run", "text": "Damped.",
     "state": {"mode": "trajectory", "time": 4, "method": {"name": "dls", "lambda": 0.25}}},
    {"title": "Live", "text": "Drag.", "state": {"mode": "live"}}]}
})";

class LessonCommand : public ::testing::Test {
 protected:
  void SetUp() override { path_ = directory_.write("cli-lesson.json", kLessonScene); }

  TempDirectory directory_;
  std::string path_;
};

TEST_F(LessonCommand, TextGivesEveryStepWithItsStateAndFigures) {
  const auto run = runCliArgs({"lesson", path_});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(run.err.empty()) << run.err;
  for (const char* expected :
       {"Step 1 of 3: Rates", "Step 2 of 3: Run", "Step 3 of 3: Live", "Least norm.",
        "mode rates, method pinv", "mode trajectory, t = 4 s, method dls (lambda = 0.25)",
        "mode live", "joint 2, target", "The arrows.", "dq/dt:", "|x - x^d|:", " mm"})
    EXPECT_NE(run.out.find(expected), std::string::npos) << expected << "\n" << run.out;
}

TEST_F(LessonCommand, JsonFiguresAgreeWithTheScene) {
  const auto run = runCliArgs({"lesson", path_, "--json"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_EQ(report["name"], "cli-lesson");
  EXPECT_EQ(report["title"], "A lesson for the CLI");
  ASSERT_EQ(report["steps"].size(), 3u);
  const Scenario scene = loadScenarioFile(path_);

  // Rates: J_e q-dot = x-dot at a regular posture.
  const nlohmann::json& rates = report["steps"][0];
  EXPECT_EQ(rates["state"]["mode"], "rates");
  EXPECT_EQ(rates["state"]["method"]["name"], "pinv");
  EXPECT_EQ(rates["state"]["highlight"][0]["joint"], 2);
  const std::vector<double> qdot = rates["figures"]["qdot"];
  const Eigen::MatrixXd jacobian =
      endEffectorJacobian(scene.problem.model, scene.plan.initialPosture);
  const Eigen::Vector2d achieved = jacobian * Eigen::Map<const Eigen::VectorXd>(qdot.data(), 3);
  EXPECT_NEAR(achieved[0], 0.5, 1e-9);
  EXPECT_NEAR(achieved[1], 0.0, 1e-9);

  // Trajectory: the instant nearest t = 4 s (dt = 0.1 s), x = f(q), the error in mm.
  const nlohmann::json& trajectory = report["steps"][1];
  EXPECT_EQ(trajectory["state"]["time"], 4.0);
  EXPECT_EQ(trajectory["state"]["method"]["lambda"], 0.25);
  const nlohmann::json& figures = trajectory["figures"];
  EXPECT_NEAR(figures["time"].get<double>(), 4.0, 1e-9);
  const std::vector<double> q = figures["q"];
  const std::vector<double> x = figures["x"];
  const Eigen::VectorXd f =
      forwardKinematics(scene.problem.model, Eigen::Map<const Eigen::VectorXd>(q.data(), 3));
  EXPECT_NEAR(f[0], x[0], 1e-12);
  EXPECT_NEAR(f[1], x[1], 1e-12);
  const std::vector<double> desired = figures["x_desired"];
  EXPECT_NEAR(figures["error_mm"].get<double>(),
              1e3 * std::hypot(desired[0] - x[0], desired[1] - x[1]), 1e-9);

  // Live: q and x at the initial posture.
  const nlohmann::json& live = report["steps"][2]["figures"];
  EXPECT_EQ(live["mode"], "live");
  EXPECT_EQ(live["q"].size(), 3u);
}

TEST_F(LessonCommand, ASceneWithoutALessonIsBadInputNamingIt) {
  const std::string plain = directory_.write(
      "plain.json", R"({"version": 1, "name": "plain", "arm": "PRR", "initial_posture": [0, 0, 0],
                       "target": [1, 0.2], "method": {"name": "dls"}})");
  const auto run = runCliArgs({"lesson", plain});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_TRUE(run.out.empty());
  EXPECT_NE(run.err.find(plain), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("has no lesson"), std::string::npos) << run.err;
}

TEST(LessonCommandName, AnUnknownNameIsBadInputNamingIt) {
  const auto run = runCliArgs({"lesson", "no-such-scene"});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("no-such-scene"), std::string::npos) << run.err;
}

TEST(LessonCommandName, TheNameIsRequired) {
  const auto run = runCliArgs({"lesson"});
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("scenario"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace redlab::cli
