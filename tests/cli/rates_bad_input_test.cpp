// Every kind of bad input ends with exit code 2 and one stderr line naming the flag.

#include <gtest/gtest.h>

#include <ostream>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace redlab::cli::testing {
namespace {

struct BadInput {
  std::string label;
  std::vector<std::string> args;
  std::string flag;     ///< Must appear in the message.
  std::string problem;  ///< A part of the message that says what is wrong.
};

// Names the case in test output instead of dumping its bytes.
void PrintTo(const BadInput& bad, std::ostream* os) {
  *os << bad.label;
}

std::vector<std::string> withGoodPosture(std::vector<std::string> extra) {
  std::vector<std::string> args = {"rates", "--q", "0.25,pi/12,pi/3", "--xdot", "0.5,0"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::vector<BadInput> badInputs() {
  return {
      {"TooFewJointValues",
       {"rates", "--arm", "PRR", "--q", "0.25,0.2", "--xdot", "0.5,0"},
       "--q",
       "expected 3 values (one per joint of the PRR arm), got 2"},
      {"TooManyTaskValues", {"rates", "--q", "0,0,0", "--xdot", "0.5,0,1"}, "--xdot", "got 3"},
      {"NotANumber", {"rates", "--q", "0.25,abc,1", "--xdot", "0.5,0"}, "--q", "not a number"},
      {"EmptyItem", {"rates", "--q", "0.25,,1", "--xdot", "0.5,0"}, "--q", "item 2 is empty"},
      {"TrailingComma", {"rates", "--q", "0.25,0,1,", "--xdot", "0.5,0"}, "--q", "is empty"},
      {"EmptyList", {"rates", "--q", "", "--xdot", "0.5,0"}, "--q", "empty"},
      {"NaNTypedIn", {"rates", "--q", "nan,0,0", "--xdot", "0.5,0"}, "--q", "finite"},
      {"InfinityTypedIn", {"rates", "--q", "0,0,0", "--xdot", "-inf,0"}, "--xdot", "finite"},
      {"DivisionByZero", {"rates", "--q", "0,pi/0,0", "--xdot", "0.5,0"}, "--q", "zero"},
      {"Overflow", {"rates", "--q", "0,0,0", "--xdot", "1e999,0"}, "--xdot", "out of range"},
      {"MissingQ", {"rates", "--xdot", "0.5,0"}, "--q", "required"},
      {"MissingXdot", {"rates", "--q", "0,0,0"}, "--xdot", "required"},
      {"UnknownMethod", withGoodPosture({"--method", "magic"}), "--method", "unknown method"},
      {"UnknownArm", withGoodPosture({"--arm", "RRR"}), "--arm", "unknown arm"},
      {"UnknownExtra", withGoodPosture({"--method", "config", "--extra", "elbow"}), "--extra",
       "unknown"},
      {"ExtraForDls", withGoodPosture({"--extra", "orientation"}), "--extra",
       "does not use an additional task"},
      {"UnknownTaskSpace", withGoodPosture({"--task", "speed"}), "--task", "unknown"},
      {"NegativeLambda", withGoodPosture({"--lambda", "-0.1"}), "--lambda", ">= 0"},
      {"NaNLambda", withGoodPosture({"--lambda", "NaN"}), "--lambda", "finite"},
      {"NegativeDampingWeight", withGoodPosture({"--method", "config", "--wv", "0.1,-0.1,0.1"}),
       "--wv", ">= 0"},
      {"NegativeTaskWeight",
       withGoodPosture({"--method", "config", "--extra", "orientation", "--wc", "-1"}), "--wc",
       ">= 0"},
      {"ZeroMainWeight", withGoodPosture({"--method", "config", "--we", "3,0"}), "--we", "> 0"},
      {"WrongMainWeightCount", withGoodPosture({"--method", "config", "--we", "3"}), "--we",
       "expected 2 values"},
      {"WrongTaskWeightCount",
       withGoodPosture({"--method", "config", "--extra", "orientation", "--wc", "1,1"}), "--wc",
       "expected 1 value"},
      {"WrongZdotCount",
       withGoodPosture({"--method", "priority", "--extra", "joints", "--zdot", "0,0"}), "--zdot",
       "expected 3 values"},
      {"ZdotWithoutExtra", withGoodPosture({"--method", "config", "--zdot", "pi/12"}), "--zdot",
       "--extra"},
      {"WcWithoutExtra", withGoodPosture({"--method", "config", "--wc", "1"}), "--wc", "--extra"},
      {"AugmentedWithoutExtra", withGoodPosture({"--method", "augmented"}), "--extra",
       "r = n - m = 1"},
      {"AugmentedWithTooManyRows", withGoodPosture({"--method", "augmented", "--extra", "joints"}),
       "--extra", "has 3 rows"},
      {"SecondaryVectorForPinv", withGoodPosture({"--method", "pinv", "--v", "1,0,0"}), "--v",
       "only nullspace"},
      {"SecondaryVectorForTheDefaultMethod", withGoodPosture({"--v", "1,0,0"}), "--v",
       "only nullspace"},
      {"WrongSecondaryCount", withGoodPosture({"--method", "nullspace", "--v", "1,0"}), "--v",
       "expected 3 values"},
      {"LambdaForPinv", withGoodPosture({"--method", "pinv", "--lambda", "0.1"}), "--lambda",
       "does not use"},
      {"WeightsForDls", withGoodPosture({"--wv", "1,1,1"}), "--wv", "only config"},
      {"UnknownFlag", withGoodPosture({"--bogus"}), "--bogus", "not expected"},
      {"FlagWithoutValue", withGoodPosture({"--lambda"}), "--lambda", "missing"},
      {"RepeatedFlag", withGoodPosture({"--q", "0,0,0"}), "--q", ""},
      {"StrayPositional", withGoodPosture({"0.5"}), "0.5", "not expected"},
      {"NoCommand", {}, "rates", "command is required"},
      {"UnknownCommand", {"solve"}, "solve", "unknown command"},
  };
}

class BadInputTest : public ::testing::TestWithParam<BadInput> {};

TEST_P(BadInputTest, ExitsWithTwoAndOneLineNamingTheFlag) {
  const BadInput& bad = GetParam();
  for (bool json : {false, true}) {
    std::vector<std::string> args = bad.args;
    if (json && !args.empty() && args.front() == "rates")
      args.push_back("--json");
    const CliRun run = runCliArgs(args);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(lineCount(run.err), 1) << run.err;
    EXPECT_EQ(run.err.rfind("redundancy-cli: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find(bad.flag), std::string::npos) << run.err;
    EXPECT_NE(run.err.find(bad.problem), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty()) << "nothing is computed from bad input:\n" << run.out;
    EXPECT_FALSE(mentionsNan(run.err));
  }
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputTest, ::testing::ValuesIn(badInputs()),
                         [](const ::testing::TestParamInfo<BadInput>& info) {
                           return info.param.label;
                         });

}  // namespace
}  // namespace redlab::cli::testing
