// Help, the methods list, and properties every rates call keeps: one JSON object, exit codes,
// no NaN in any output.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/methods/velocity_resolver.h"

namespace redlab::cli::testing {
namespace {

TEST(CliCommands, HelpExitsWithZero) {
  for (const char* line : {"--help", "-h", "rates --help", "methods --help"}) {
    const CliRun run = runCliLine(line);
    EXPECT_EQ(run.exitCode, 0) << line << "\n" << run.err;
    EXPECT_NE(run.out.find("Usage: redundancy-cli"), std::string::npos) << run.out;
  }
  const CliRun rates = runCliLine("rates --help");
  for (const char* flag : {"--arm", "--q", "--xdot", "--method", "--lambda", "--we", "--wc", "--wv",
                           "--extra", "--zdot", "--v", "--verbose", "--json", "--task"})
    EXPECT_NE(rates.out.find(flag), std::string::npos) << flag;
  EXPECT_NE(rates.out.find("Exit codes: 0 ok, 2 bad input, 3"), std::string::npos);
}

TEST(CliCommands, MethodsListsEveryKeyWithItsEquations) {
  const CliRun run = runCliLine("methods");
  EXPECT_EQ(run.exitCode, 0);
  for (const MethodInfo& info : methodCatalogue()) {
    EXPECT_NE(run.out.find(info.key), std::string::npos) << info.key;
    EXPECT_NE(run.out.find(info.equations), std::string::npos) << info.equations;
  }
  const CliRun json = runCliLine("methods --json");
  const nlohmann::json list = nlohmann::json::parse(json.out);
  ASSERT_EQ(list.size(), methodCatalogue().size());
  EXPECT_EQ(list[0]["key"], "pinv");
}

TEST(CliCommands, NegativeValuesAndPiExpressionsAreAccepted) {
  const CliRun run =
      runCliArgs({"rates", "--q", "-0.25,-pi/2,2*pi/3", "--xdot", "-0.5,0", "--json"});
  EXPECT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  EXPECT_NEAR(report["problem"]["q"][1].get<double>(), -3.14159265358979 / 2, 1e-12);
  EXPECT_DOUBLE_EQ(report["problem"]["xdot"][0].get<double>(), -0.5);
}

TEST(CliCommands, OtherArmsTasksAndExtras) {
  // RRP: the orientation task has J_c = [1 1 0].
  const CliRun rrp = runCliLine(
      "rates --arm RRP --q 0.3,0.4,0.1 --xdot 0.1,0.2 --method augmented --extra orientation "
      "--zdot 0.1 --json");
  EXPECT_EQ(rrp.exitCode, 0) << rrp.err;
  const nlohmann::json rrpReport = nlohmann::json::parse(rrp.out);
  EXPECT_EQ(rrpReport["qdot_units"], nlohmann::json({"rad/s", "rad/s", "m/s"}));
  EXPECT_NEAR(rrpReport["extra_error"][0].get<double>(), 0.0, 1e-12);

  // The full pose of the PRR arm leaves no redundancy: the pseudo-inverse is the inverse.
  const CliRun pose =
      runCliLine("rates --task pose --q 0.25,pi/12,pi/3 --xdot 0.5,0,pi/12 --method pinv --json");
  EXPECT_EQ(pose.exitCode, 0) << pose.err;
  const nlohmann::json poseReport = nlohmann::json::parse(pose.out);
  ASSERT_EQ(poseReport["task_error"].size(), 3u);
  for (const auto& entry : poseReport["task_error"])
    EXPECT_NEAR(entry.get<double>(), 0.0, 1e-12);

  const CliRun joints = runCliLine(
      "rates --q 0.25,pi/12,pi/3 --xdot 0.5,0 --method config --extra joints --wc 0,1,1 --json");
  EXPECT_EQ(joints.exitCode, 0) << joints.err;
  EXPECT_EQ(nlohmann::json::parse(joints.out)["extra_error"].size(), 3u);
}

TEST(CliCommands, DampedNullSpaceUsesLambda) {
  const std::string line = "rates --q 0.25,pi/2,0 --xdot 0.5,0 --method nullspace --json";
  const nlohmann::json exact = nlohmann::json::parse(runCliLine(line).out);
  const nlohmann::json damped = nlohmann::json::parse(runCliLine(line + " --lambda 0.1").out);
  EXPECT_EQ(exact["problem"]["lambda"], 0.0);
  EXPECT_EQ(damped["problem"]["lambda"], 0.1);
  // At the singular posture the damped inverse gives Example 2.4 (b).
  EXPECT_NEAR(damped["particular_rate"][0].get<double>(), 0.2212, 1e-4);
  EXPECT_NEAR(exact["particular_rate"][0].get<double>(), 0.2222, 1e-4);
}

TEST(CliCommands, ZeroDampingConfigurationControlCanFail) {
  // Without damping and without an additional task J_e^T J_e (rank 1) is singular.
  const CliRun run = runCliLine("rates --q 0.25,pi/2,0 --xdot 0.5,0 --method config --wv 0,0,0");
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_EQ(lineCount(run.err), 1) << run.err;
}

TEST(CliCommands, NanCheckFindsTheWordOnly) {
  EXPECT_TRUE(mentionsNan("q1-dot = nan m/s"));
  EXPECT_TRUE(mentionsNan("-NaN"));
  EXPECT_FALSE(mentionsNan("\"determinant\": 0.48"));
}

TEST(CliCommands, NoOutputEverShowsNaN) {
  const std::vector<std::string> postures = {"--q 0.25,pi/12,pi/3", "--q 0.25,pi/2,0", "--q 0,0,0",
                                             "--q 0.25,pi/2,-pi/2"};
  const std::vector<std::string> methods = {
      "--method pinv",
      "--method rowrank",
      "--method nullspace --v 1,1,1",
      "--method nullspace --lambda 0.1",
      "--method augmented --extra orientation --zdot pi/12",
      "--method dls --lambda 0",
      "--method dls",
      "--method config --extra orientation --zdot pi/12 --wv 0,0,0",
      "--method config --wv 0,0,0",
      "--method config --extra joints"};
  for (const std::string& posture : postures)
    for (const std::string& method : methods)
      for (const char* mode : {"", " --verbose", " --json", " --json --verbose"}) {
        const std::string line = "rates " + posture + " --xdot 0.5,0 " + method + mode;
        const CliRun run = runCliLine(line);
        EXPECT_TRUE(run.exitCode == 0 || run.exitCode == 3) << line << "\n" << run.err;
        EXPECT_FALSE(mentionsNan(run.out + run.err)) << line << "\n" << run.out << run.err;
        if (std::string(mode).find("--json") != std::string::npos) {
          EXPECT_TRUE(nlohmann::json::accept(run.out)) << line << "\n" << run.out;
          EXPECT_TRUE(run.err.empty()) << line << "\n" << run.err;
        } else if (run.exitCode == 3) {
          EXPECT_EQ(lineCount(run.err), 1) << line << "\n" << run.err;
        }
      }
}

TEST(CliCommands, JsonHasTheFieldsEveryCallerNeeds) {
  const CliRun run = runCliLine(
      "rates --q 0.25,pi/12,pi/3 --xdot 0.5,0 --method augmented --extra orientation --json");
  const nlohmann::json report = nlohmann::json::parse(run.out);
  for (const char* key : {"method", "qdot", "task_error", "singular_values", "rank", "status",
                          "message", "extra_error", "determinant", "condition_number"})
    EXPECT_TRUE(report.contains(key)) << key;
}

}  // namespace
}  // namespace redlab::cli::testing
