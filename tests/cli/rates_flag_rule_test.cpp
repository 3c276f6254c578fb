// The flag rule of `rates`: --lambda, --gamma-max, --qdot-max and --extra/--zdot are
// accepted exactly by the methods that read them; any other method refuses the flag with exit
// 2 and one line naming the flag and the method.

#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/methods/method_description.h"

namespace redlab::cli::testing {
namespace {

const std::string kFlagRulePosture = "--arm PRR --q 0.25,pi/12,pi/3 --xdot 0.5,0";

struct FlagRule {
  std::string flag;
  std::string value;
  /// The methods that read the flag, written out here rather than taken from the catalogue,
  /// so that the test states the rule instead of repeating the code.
  std::vector<std::string> readers;
};

const std::vector<FlagRule>& rules() {
  static const std::vector<FlagRule> kRules = {
      {"--lambda", "0.1", {"dls", "nullspace", "priority", "srpriority"}},
      {"--gamma-max", "0.5", {"sdls"}},
      {"--qdot-max", "1,1,1", {"sns"}},
      {"--extra", "orientation", {"augmented", "config", "priority", "srpriority"}},
      {"--zdot", "pi/12", {"augmented", "config", "priority", "srpriority"}},
  };
  return kRules;
}

bool reads(const FlagRule& rule, const std::string& method) {
  return std::find(rule.readers.begin(), rule.readers.end(), method) != rule.readers.end();
}

// The command line for `method` with `rule`'s flag, plus what the method needs besides: the
// augmented method its one task row, and --zdot the task it is the rate of.
std::string lineFor(const std::string& method, const FlagRule& rule) {
  std::string line =
      "rates --method " + method + " " + kFlagRulePosture + " " + rule.flag + " " + rule.value;
  const bool taskGiven = rule.flag == "--extra";
  if (!taskGiven && (method == "augmented" || (rule.flag == "--zdot" && reads(rule, method))))
    line += " --extra orientation";
  return line;
}

TEST(RatesFlagRule, EveryMethodAcceptsExactlyTheFlagsItReads) {
  int accepted = 0;
  int refused = 0;
  for (const MethodInfo& info : methodCatalogue()) {
    for (const FlagRule& rule : rules()) {
      const std::string line = lineFor(info.key, rule);
      SCOPED_TRACE(line);
      const CliRun run = runCliLine(line);
      if (reads(rule, info.key)) {
        EXPECT_EQ(run.exitCode, 0) << run.err;
        EXPECT_TRUE(run.err.empty()) << run.err;
        ++accepted;
        continue;
      }
      ++refused;
      EXPECT_EQ(run.exitCode, 2) << run.out;
      EXPECT_TRUE(run.out.empty()) << run.out;
      EXPECT_EQ(lineCount(run.err), 1) << run.err;
      EXPECT_LT(run.err.size(), 300u) << run.err;
      EXPECT_NE(run.err.find(rule.flag), std::string::npos) << run.err;
      EXPECT_NE(run.err.find(std::string("--method ") + info.key), std::string::npos) << run.err;
      // The refusal names the methods that do read it.
      for (const std::string& reader : rule.readers)
        EXPECT_NE(run.err.find(reader), std::string::npos) << reader << ": " << run.err;
    }
  }
  // Each flag has at least one method on either side.
  EXPECT_GE(accepted, 5);
  EXPECT_GE(refused, 5);
}

TEST(RatesFlagRule, TheChaptersTaskMethodsStillResolveTheExtraTask) {
  // Example 2.3 (augmented) and 2.5 (config) read --extra and --zdot as before: the extra task
  // is met, e_c = 0 for the augmented method.
  const CliRun augmented = runCliLine(
      "rates " + kFlagRulePosture + " --method augmented --extra orientation --zdot pi/12 --json");
  ASSERT_EQ(augmented.exitCode, 0) << augmented.err;
  const nlohmann::json report = nlohmann::json::parse(augmented.out);
  ASSERT_TRUE(report["extra_error"].is_array()) << report;
  EXPECT_NEAR(report["extra_error"][0].get<double>(), 0.0, 1e-12);

  const CliRun config =
      runCliLine("rates " + kFlagRulePosture +
                 " --method config --extra joints --zdot 0,0,0 --wc 0,1,1 --json");
  ASSERT_EQ(config.exitCode, 0) << config.err;
  EXPECT_EQ(nlohmann::json::parse(config.out)["extra_error"].size(), 3u);
}

TEST(RatesFlagRule, ZdotWithoutExtraStillAsksForTheTask) {
  // A method that reads the additional task but was given no task: the old hint stays.
  const CliRun run = runCliLine("rates " + kFlagRulePosture + " --method config --zdot pi/12");
  EXPECT_EQ(run.exitCode, 2);
  EXPECT_NE(run.err.find("--zdot"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--extra orientation"), std::string::npos) << run.err;
}

TEST(RatesFlagRule, HelpSaysWhichMethodsReadTheExtraTask) {
  const CliRun run = runCliLine("rates --help");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::size_t extra = run.out.find("--extra");
  ASSERT_NE(extra, std::string::npos);
  EXPECT_NE(run.out.find("augmented, config, priority, srpriority", extra), std::string::npos)
      << run.out;
}

}  // namespace
}  // namespace redlab::cli::testing
