// The methods beyond chapter 2 on the command line: each flag is taken exactly by the methods
// that read it, bad values name the flag or field (exit 2), wln at a limit exits 3 naming the
// joint, and the JSON reports carry the diagnostics (task scale and saturated joints of sns).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/methods/method_description.h"
#include "temp_directory.h"

namespace redlab {
namespace {

using cli::testing::CliRun;

const char* const kNewMethods[] = {"priority", "srpriority", "wln", "sdls", "sns"};
const std::string kPosture = "--q 0.25,pi/12,pi/3 --xdot 0.5,0";

void expectBadFlag(const std::string& line, const std::string& flag) {
  const CliRun run = cli::testing::runCliLine(line);
  EXPECT_EQ(run.exitCode, 2) << line << "\n" << run.out;
  EXPECT_NE(run.err.find(flag), std::string::npos) << line << ": " << run.err;
  EXPECT_LT(run.err.size(), 300u);
  EXPECT_EQ(cli::testing::lineCount(run.err), 1);
}

TEST(BeyondMethodsCli, EachRunsInRatesAndIsListedWithItsEquations) {
  const nlohmann::json list = nlohmann::json::parse(cli::testing::runCliLine("methods --json").out);
  for (const char* key : kNewMethods) {
    SCOPED_TRACE(key);
    const CliRun run =
        cli::testing::runCliLine(std::string("rates --method ") + key + " " + kPosture + " --json");
    ASSERT_EQ(run.exitCode, 0) << run.err;
    const nlohmann::json report = nlohmann::json::parse(run.out);
    EXPECT_EQ(report["method"], key);
    EXPECT_EQ(report["status"], "ok");
    bool listed = false;
    for (const nlohmann::json& entry : list)
      if (entry["key"] == key) {
        listed = true;
        EXPECT_EQ(entry["equations"], methodInfo(*methodFromKey(key)).equations);
        EXPECT_FALSE(entry["reference"].get<std::string>().empty());
      }
    EXPECT_TRUE(listed);
    const CliRun text =
        cli::testing::runCliLine(std::string("rates --method ") + key + " " + kPosture);
    EXPECT_EQ(text.exitCode, 0);
    EXPECT_NE(text.out.find(methodInfo(*methodFromKey(key)).title), std::string::npos);
  }
}

TEST(BeyondMethodsCli, FlagsAreTakenExactlyByTheMethodsThatReadThem) {
  struct Flag {
    const char* text;
    std::vector<std::string> readers;
  };
  const Flag flags[] = {{"--lambda 0.1", {"dls", "nullspace", "priority", "srpriority"}},
                        {"--gamma-max 0.5", {"sdls"}},
                        {"--qdot-max 1,1,1", {"sns"}}};
  for (const MethodInfo& info : methodCatalogue()) {
    for (const Flag& flag : flags) {
      const bool reads =
          std::find(flag.readers.begin(), flag.readers.end(), info.key) != flag.readers.end();
      std::string line =
          std::string("rates --method ") + info.key + " " + kPosture + " " + flag.text;
      if (info.needsRedundancyRows)
        line += " --extra orientation";
      const CliRun run = cli::testing::runCliLine(line);
      SCOPED_TRACE(line);
      if (reads) {
        EXPECT_EQ(run.exitCode, 0) << run.err;
      } else {
        EXPECT_EQ(run.exitCode, 2);
        const std::string name = std::string(flag.text).substr(0, std::string(flag.text).find(' '));
        EXPECT_NE(run.err.find(name), std::string::npos) << run.err;
      }
    }
  }
}

TEST(BeyondMethodsCli, BadValuesNameTheFlag) {
  expectBadFlag("rates --method sdls " + kPosture + " --gamma-max 0", "--gamma-max");
  expectBadFlag("rates --method sdls " + kPosture + " --gamma-max abc", "--gamma-max");
  expectBadFlag("rates --method sns " + kPosture + " --qdot-max 1,1", "--qdot-max");
  expectBadFlag("rates --method sns " + kPosture + " --qdot-max 1,-1,1", "--qdot-max");
  expectBadFlag("rates --method sns " + kPosture + " --qdot-max --json", "--qdot-max");
  expectBadFlag("rates --method priority " + kPosture + " --lambda -1", "--lambda");
}

TEST(BeyondMethodsCli, SnsReportsTheTaskScaleAndTheSaturatedJoints) {
  const CliRun run = cli::testing::runCliLine(
      "rates --method sns --q 0.25,pi/12,pi/3 --xdot 3,0 --qdot-max 1,1,1 --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;  // slowed, not failed
  const nlohmann::json report = nlohmann::json::parse(run.out);
  const double scale = report["task_scale"].get<double>();
  EXPECT_GT(scale, 0.0);
  EXPECT_LT(scale, 1.0);
  ASSERT_FALSE(report["saturated_joints"].empty());
  for (const nlohmann::json& joint : report["saturated_joints"]) {
    const int index = joint.get<int>() - 1;
    EXPECT_NEAR(std::abs(report["qdot"][index].get<double>()), 1.0, 1e-15);
  }
  for (const nlohmann::json& rate : report["qdot"])
    EXPECT_LE(std::abs(rate.get<double>()), 1.0 + 1e-12);
  // J q-dot = s x-dot: the task error is (s - 1) x-dot.
  EXPECT_NEAR(report["task_error"][0].get<double>(), (scale - 1.0) * 3.0, 1e-9);
  EXPECT_NEAR(report["task_error"][1].get<double>(), 0.0, 1e-9);
  const CliRun text = cli::testing::runCliLine(
      "rates --method sns --q 0.25,pi/12,pi/3 --xdot 3,0 --qdot-max 1,1,1");
  EXPECT_NE(text.out.find("Task scale s = "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("slowed"), std::string::npos);
}

const char* const kLimitedArm = R"({"version": 1, "name": "limited", "arm": {"name": "PRR",
  "joints": [{"type": "P", "length": 0}, {"type": "R", "length": 0.5},
             {"type": "R", "length": 0.5, "limits": {"lower": -1, "upper": 1.2}}]},
  "initial_posture": [0.25, 0.3, 1.2], "target": [0.8, 0.5], "method": {"name": "wln"}})";

TEST(BeyondMethodsCli, WlnAtALimitExitsThreeNamingTheJoint) {
  cli::testing::TempDirectory directory;
  const std::string arm = directory.write("limited.json", kLimitedArm);
  const CliRun atLimit =
      cli::testing::runCliArgs({"rates", "--method", "wln", "--arm", arm, "--xdot", "0.1,0"});
  EXPECT_EQ(atLimit.exitCode, 3);
  EXPECT_NE(atLimit.err.find("joint 3"), std::string::npos) << atLimit.err;
  const CliRun inside = cli::testing::runCliArgs({"rates", "--method", "wln", "--arm", arm, "--q",
                                                  "0.25,0.3,1.1", "--xdot", "0.1,0", "--json"});
  ASSERT_EQ(inside.exitCode, 0) << inside.err;
  const nlohmann::json report = nlohmann::json::parse(inside.out);
  EXPECT_EQ(report["weights"][0], 1.0);
  EXPECT_GT(report["weights"][2].get<double>(), 1.0);
  const CliRun run = cli::testing::runCliArgs({"run", arm});
  EXPECT_EQ(run.exitCode, 3);
  EXPECT_NE(run.err.find("joint 3"), std::string::npos) << run.err << run.out;
}

TEST(BeyondMethodsCli, ScenarioFieldsAreCheckedAndNamed) {
  cli::testing::TempDirectory directory;
  const auto scene = [&](const std::string& name, const std::string& method) {
    return directory.write(name + ".json",
                           R"({"version": 1, "name": ")" + name +
                               R"(", "arm": "PRR", "initial_posture": [0.25, 0.3, 1.0],
      "target": [0.9, 0.4], "method": )" +
                               method + "}");
  };
  const std::pair<std::string, std::string> bad[] = {
      {R"({"name": "sns", "qdot_max": [1, 1]})", "method.qdot_max"},
      {R"({"name": "sns", "qdot_max": [1, 0, 1]})", "method.qdot_max"},
      {R"({"name": "sdls", "gamma_max": 0})", "method.gamma_max"},
      {R"({"name": "priority", "lambda": -0.5})", "method.lambda"},
      {R"({"name": "sns", "qdot_max": "fast"})", "method.qdot_max"}};
  int index = 0;
  for (const auto& [method, field] : bad) {
    const CliRun run =
        cli::testing::runCliArgs({"run", scene("bad" + std::to_string(index++), method)});
    EXPECT_EQ(run.exitCode, 2) << method;
    EXPECT_NE(run.err.find(field), std::string::npos) << run.err;
    EXPECT_EQ(cli::testing::lineCount(run.err), 1) << run.err;
  }
  for (const char* key : kNewMethods) {
    const CliRun run = cli::testing::runCliArgs(
        {"run", scene(std::string("good-") + key, std::string(R"({"name": ")") + key + "\"}"),
         "--json"});
    EXPECT_EQ(run.exitCode, 0) << key << ": " << run.err;
  }
}

}  // namespace
}  // namespace redlab
