// The rules behind the bad-input corpus, checked where they accept input: whole numbers read
// alike in flags and files, the magnitude limit shared with the scenario format, messages
// shortened in the middle, and the warning about implausible joint rates.

#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "cli/argument_check.h"
#include "cli/input_error.h"
#include "cli/message_text.h"
#include "cli/number_parsing.h"
#include "cli/rates_outcome.h"
#include "cli_runner.h"
#include "redlab/scenario/scenario.h"
#include "redlab/text/number_format.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

TEST(WholeNumbers, FlagValuesAreCheckedAgainstTheirRange) {
  EXPECT_EQ(parseWholeNumberFlag("--steps", "010", 1, 100), 10);
  EXPECT_EQ(parseWholeNumberFlag("--steps", "1e2", 1, 100), 100);
  EXPECT_THROW(parseWholeNumberFlag("--steps", "1e3", 1, 100), InputError);
  EXPECT_THROW(parseWholeNumberFlag("--steps", "9e99", 1, 100), InputError);
  try {
    parseWholeNumberFlag("--steps", "", 1, 100);
    FAIL() << "accepted an empty value";
  } catch (const InputError& error) {
    EXPECT_EQ(std::string(error.what()),
              "--steps: must be a whole number from 1 to 100, got an empty value");
  }
}

// The file's "intervals" and the flag's --steps read 1e3 the same way, and 010 is ten.
TEST(WholeNumbers, StepsAndIntervalsFollowTheSameRule) {
  const TempDirectory directory;
  const std::string file = directory.write("n.json", R"({"version": 1, "name": "n", "arm": "PRR",
    "initial_posture": [0, 0.5, 0.5], "target": [1.25, 0.25], "method": {"name": "dls"},
    "trajectory": {"intervals": 1e3}})");
  const CliRun fromFile = runCliArgs({"run", file, "--json"});
  ASSERT_EQ(fromFile.exitCode, 0) << fromFile.err;
  EXPECT_EQ(nlohmann::json::parse(fromFile.out)["intervals"], 1000);
  const CliRun fromFlag = runCliArgs({"run", file, "--steps", "1e3", "--json"});
  ASSERT_EQ(fromFlag.exitCode, 0) << fromFlag.err;
  EXPECT_EQ(nlohmann::json::parse(fromFlag.out)["intervals"], 1000);
  const CliRun octalLooking = runCliArgs({"run", file, "--steps", "010", "--json"});
  ASSERT_EQ(octalLooking.exitCode, 0) << octalLooking.err;
  EXPECT_EQ(nlohmann::json::parse(octalLooking.out)["intervals"], 10);
}

// The CLI's limit must be the file format's: a value a file refuses is refused as a flag too,
// and the largest value a file accepts is accepted as a flag.
TEST(MagnitudeLimit, IsTheScenarioFormatsLimit) {
  const auto fileAccepts = [](double lambda) {
    char number[64];
    std::snprintf(number, sizeof number, "%.17g", lambda);
    const std::string text =
        std::string(R"({"version": 1, "name": "m", "arm": "PRR", "initial_posture": [0, 0.5, 0.5],
      "target": [1.25, 0.25], "method": {"name": "dls", "lambda": )") +
        number + "}}";
    try {
      parseScenario(text, "<limit>");
      return true;
    } catch (const ScenarioError&) {
      return false;
    }
  };
  const double above = kLargestInputMagnitude * (1.0 + 1e-9);
  EXPECT_TRUE(fileAccepts(kLargestInputMagnitude));
  EXPECT_FALSE(fileAccepts(above));
  EXPECT_EQ(runCliLine("rates --q 0.25,pi/12,pi/3 --xdot 0.5,0 --lambda 1e12").exitCode, 0);
  EXPECT_EQ(runCliLine("rates --q 0.25,pi/12,pi/3 --xdot 0.5,0 --lambda 1.000000001e12").exitCode,
            2);
}

TEST(ImplausibleJointRates, AreAnsweredWithAWarning) {
  // At Example 2.2 b's singular posture a y-rate is out of range; lambda = 1e-160 barely damps.
  const std::string line = "rates --q 0.25,pi/2,0 --xdot 0.5,0.5 --lambda 1e-160";
  const CliRun text = runCliLine(line);
  EXPECT_EQ(text.exitCode, 0) << text.err;
  EXPECT_EQ(lineCount(text.err), 1) << text.err;
  EXPECT_NE(text.err.find("warning: q"), std::string::npos) << text.err;
  EXPECT_NE(text.err.find("exceeds 1000"), std::string::npos) << text.err;
  EXPECT_NE(text.err.find("--lambda"), std::string::npos) << text.err;

  const CliRun json = runCliLine(line + " --json");
  EXPECT_EQ(json.exitCode, 0);
  EXPECT_TRUE(json.err.empty()) << json.err;
  const nlohmann::json report = nlohmann::json::parse(json.out);
  ASSERT_EQ(report["warnings"].size(), 1u) << json.out;
  EXPECT_NE(report["warnings"][0].get<std::string>().find("singular"), std::string::npos);
}

TEST(ImplausibleJointRates, AreNotClaimedForOrdinaryAnswers) {
  const CliRun run = runCliLine("rates --q 0.25,pi/12,pi/3 --xdot 0.5,0 --json");
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const nlohmann::json report = nlohmann::json::parse(run.out);
  ASSERT_TRUE(report.contains("warnings"));
  EXPECT_TRUE(report["warnings"].empty());
  // The bound is stated in the help, from the same constant.
  const CliRun help = runCliLine("rates --help");
  EXPECT_NE(help.out.find(formatNumber(kLargestPlausibleJointRate) + " rad/s or m/s"),
            std::string::npos)
      << help.out;
}

TEST(MessageText, ElidesInTheMiddle) {
  EXPECT_EQ(elideMiddle("short", 10), "short");
  EXPECT_EQ(elideMiddle("abcdefghijklmnopqrstuvwxyz", 11), "abcd...wxyz");
  EXPECT_EQ(elideMiddle(std::string(5000, '7'), 40).size(), 40u);
  // A UTF-8 character is never cut in two.
  const std::string greek = "\u03bb\u03bb\u03bb\u03bb\u03bb\u03bb\u03bb\u03bb\u03bb\u03bb";
  const std::string cut = elideMiddle(greek, 10);
  EXPECT_EQ(cut, "\u03bb\u03bb...\u03bb");
}

TEST(MessageText, QuotesWhatWasTypedOnOneLine) {
  EXPECT_EQ(quoteTyped(""), "an empty value");
  EXPECT_EQ(quoteTyped("0x10"), "'0x10'");
  EXPECT_EQ(quoteTyped("a\nb"), "'a\\x0ab'");
  EXPECT_LE(quoteTyped(std::string(5000, '1')).size(), 42u);
  EXPECT_EQ(singleLine("one\ntwo\r"), "one two ");
}

TEST(MessageText, ShortensEveryPartOfAScenarioError) {
  const ScenarioError error(std::string(3000, 's'), std::string(3000, 'f'), std::string(3000, 'p'),
                            12, 34);
  const std::string message = compactScenarioMessage(error);
  EXPECT_LT(message.size() + std::string("redundancy-cli: \n").size(), kMaxMessageLength);
  EXPECT_NE(message.find(":12:34: "), std::string::npos) << message;
}

TEST(ArgumentCheck, SuggestsByEditDistance) {
  EXPECT_EQ(editDistance("rate", "rates"), 1u);
  EXPECT_EQ(editDistance("rn", "run"), 1u);
  EXPECT_EQ(editDistance("solve", "run"), 5u);
  EXPECT_EQ(editDistance("", "abc"), 3u);
  const CliRun run = runCliLine("rtaes --q 0,0,0");
  EXPECT_NE(run.err.find("did you mean rates?"), std::string::npos) << run.err;
  const CliRun far = runCliLine("solve");
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << far.err;
}

// Negative numbers start with '-' but are values, not flags.
TEST(ArgumentCheck, NegativeValuesAreNotMistakenForFlags) {
  const CliRun run = runCliLine("rates --q -0.25,pi/12,pi/3 --xdot -0.5,-0.1");
  EXPECT_EQ(run.exitCode, 0) << run.err;
  const CliRun single =
      runCliLine("rates --q 0.25,pi/12,pi/3 --xdot 0.5,0 --method nullspace --v -1,0,0");
  EXPECT_EQ(single.exitCode, 0) << single.err;
}

}  // namespace
}  // namespace redlab::cli::testing
