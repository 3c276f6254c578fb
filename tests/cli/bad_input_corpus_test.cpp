// The bad-input corpus of redundancy-cli: one table of command lines, each of which must end
// with exit code 2, nothing on stdout (so no "nan" or "inf" either) and one stderr line of under
// 300 characters that names the flag or the field to fix. It covers every class of mistake
// a hostile tour found (integers, nesting and long values, paths that are not files, values printed
// as given, CLI11's misleading texts, huge finite numbers) beside the classic typing mistakes.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cctype>
#include <filesystem>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "cli/message_text.h"
#include "cli_runner.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

struct CorpusCase {
  std::string label;
  /// The command line; "{dir}" stands for the directory of the fixture files below.
  std::vector<std::string> args;
  /// Each must appear in the message: the flag or field first, then what is wrong.
  std::vector<std::string> present;
  /// Must not appear: the misleading text the old message had.
  std::vector<std::string> absent{};
};

void PrintTo(const CorpusCase& corpusCase, std::ostream* os) {
  *os << corpusCase.label;
}

const std::string kManyDigits(5000, '7');
const std::string kLongWord(5000, 'q');

constexpr const char* kScenarioHead =
    R"({"version": 1, "name": "corpus", "arm": "PRR", "initial_posture": [0, 0.5, 0.5],
        "target": [1.25, 0.25], "method": {"name": "dls"})";

// The PRR arm around a small circle, with `trajectory` members.
std::string circleScene(const std::string& trajectory) {
  return R"({"version": 1, "name": "corpus", "arm": "PRR", "initial_posture": [0, 0.5, 0.5],
      "method": {"name": "dls"}, "path": {"type": "circle", "centre": [0.8, 0.6]},
      "trajectory": {)" +
         trajectory + "}}";
}

// Files the table refers to, made once for the whole suite.
class CorpusFiles {
 public:
  CorpusFiles() {
    directory_.write("deep.json", "{\"version\": 1, \"a\": " + std::string(100000, '[') +
                                      std::string(100000, ']') + "}");
    directory_.write("intervals.json",
                     std::string(kScenarioHead) + R"(, "trajectory": {"intervals": 10000001}})");
    directory_.write("deceleration.json",
                     std::string(kScenarioHead) + R"(, "trajectory": {"deceleration": 2000}})");
    directory_.write("fraction.json",
                     std::string(kScenarioHead) + R"(, "trajectory": {"intervals": 10.5}})");
    directory_.write("digits.json", std::string(kScenarioHead) + R"(, "trajectory": {"period": )" +
                                        kManyDigits + "}}");
    directory_.write("key.json", std::string(kScenarioHead) + ", \"" + kLongWord + "\": 1}");
    directory_.write("value.json",
                     R"({"version": 1, "name": "corpus", "arm": "PRR",
        "initial_posture": [0, 0.5, 0.5], "target": [1.25, 0.25], "method": {"name": ")" +
                         kLongWord + "\"}}");
    // K_p dt = K_p T / N: 10000 * 10 / 1000 = 100 with Euler; 2.5 and 2.9 with RK4.
    directory_.write("gain.json", circleScene(R"("path_gain": 10000)"));
    directory_.write("gain-rk4.json", circleScene(R"("path_gain": 250, "integrator": "rk4")"));
    directory_.write("gain-rk4-past.json", circleScene(R"("path_gain": 290, "integrator": "rk4")"));
    // A buffer of 5 on a range of 0.2 rad: the limit task would be active at every posture.
    directory_.write("buffer.json", R"({"version": 1, "name": "corpus",
        "arm": {"joints": [{"type": "P", "length": 0}, {"type": "R", "length": 0.5},
          {"type": "R", "length": 0.5, "limits": {"lower": -0.1, "upper": 0.1, "buffer": 5}}]},
        "initial_posture": [0, 0.5, 0.05], "target": [1.25, 0.25], "method": {"name": "config"},
        "tasks": [{"type": "joint_limits"}]})");
    ::mkfifo(directory_.file("fifo.json").c_str(), 0600);
    std::filesystem::create_symlink("/dev/zero", directory_.file("zero.json"));
    std::filesystem::create_directory(directory_.file("folder.json"));
  }
  std::string path() const { return directory_.path(); }

 private:
  TempDirectory directory_;
};

std::vector<std::string> goodRates(std::vector<std::string> extra) {
  std::vector<std::string> args = {"rates", "--q", "0.25,pi/12,pi/3", "--xdot", "0.5,0"};
  args.insert(args.end(), extra.begin(), extra.end());
  return args;
}

std::vector<CorpusCase> corpus() {
  const std::string longPath = "/" + std::string(4000, 'd') + "/scenario.json";
  return {
      // Item 4: counts are decimal whole numbers, as in a file.
      {"StepsHex", {"run", "example-2.6", "--steps", "0x10"}, {"--steps", "'0x10'", "decimal"}},
      {"StepsFraction", {"run", "example-2.6", "--steps", "10.5"}, {"--steps", "'10.5'", "whole"}},
      {"StepsPi", {"run", "example-2.6", "--steps", "pi"}, {"--steps", "'pi'"}},
      {"StepsOverflow", {"run", "example-2.6", "--steps", "1e999"}, {"--steps", "'1e999'"}},
      {"StepsAboveRange", {"run", "example-2.6", "--steps", "1e8"}, {"--steps", "'1e8'"}},
      {"StepsZero", {"run", "example-2.6", "--steps", "0"}, {"--steps", "from 1 to 10000000"}},
      // Item 10: alpha > N overshoots from the first step and diverges (Example 2.6: alpha 2).
      {"StepsBelowDeceleration",
       {"run", "example-2.6", "--steps", "1"},
       {"--steps", "alpha = 2", "alpha <= N"}},
      {"DecelerationAboveN",
       {"run", "{dir}/deceleration.json"},
       {"trajectory.deceleration", "at most N = 1000"},
       {"Residual", "inf"}},
      {"StepsNegativeOctal", {"run", "example-2.6", "--steps", "-010"}, {"--steps", "'-010'"}},
      {"FileIntervalsFraction", {"run", "{dir}/fraction.json"}, {"trajectory.intervals", "10.5"}},
      // Item 5: deep nesting and long values stay one short line.
      {"DeepNesting", {"run", "{dir}/deep.json"}, {"deep.json:1:", "a[0]", "nested more than 32"}},
      {"ManyDigitsInAFile", {"run", "{dir}/digits.json"}, {"trajectory.period", "too large"}},
      {"LongUnknownKey", {"run", "{dir}/key.json"}, {"unknown field", "..."}},
      {"LongUnknownValue", {"run", "{dir}/value.json"}, {"method.name", "unknown method", "..."}},
      {"ManyDigitsInAFlag", goodRates({"--lambda", kManyDigits}), {"--lambda", "out of range"}},
      {"ManyDigitsInAList",
       {"rates", "--q", kManyDigits + ",0,0", "--xdot", "0.5,0"},
       {"--q", "item 1", "..."}},
      {"LongUnknownFlag", goodRates({"--" + kLongWord}), {"rates", "not expected", "..."}},
      {"LongMissingPath", {"run", longPath}, {"no such file", "..."}},
      {"LongUnknownMethod", goodRates({"--method", kLongWord}), {"--method", "unknown method"}},
      // Item 6: paths that exist but are not scenario files.
      {"Directory", {"run", "{dir}/folder.json"}, {"folder.json", "is a directory"}},
      {"RootTmp", {"run", "/tmp"}, {"/tmp", "is a directory"}},
      {"DevZero", {"run", "/dev/zero"}, {"/dev/zero", "is not a regular file"}},
      {"DevNull", {"run", "/dev/null"}, {"/dev/null", "is not a regular file"}},
      {"Fifo", {"run", "{dir}/fifo.json"}, {"fifo.json", "is not a regular file (a FIFO)"}},
      {"SymlinkToDevice", {"run", "{dir}/zero.json"}, {"zero.json", "is not a regular file"}},
      {"ArmIsADirectory", goodRates({"--arm", "/tmp"}), {"--arm", "is a directory"}},
      {"ArmIsAFifo", goodRates({"--arm", "{dir}/fifo.json"}), {"--arm", "FIFO"}},
      // Item 7: values printed as given.
      {"FileIntervalsTooMany",
       {"run", "{dir}/intervals.json"},
       {"trajectory.intervals", "got 10000001"},
       {"1e+07"}},
      {"StepsEmpty",
       {"run", "example-2.6", "--steps", ""},
       {"--steps", "an empty value"},
       {"got 0"}},
      {"LambdaAsTyped", goodRates({"--lambda", "-1e-3"}), {"--lambda", "got '-1e-3'"}},
      // Item 8: CLI11's texts made right.
      {"MisspeltCommand",
       {"rate", "--arm", "PRR", "--q", "0,0,0"},
       {"unknown command 'rate'", "did you mean rates?"},
       {"0,0,0 --q PRR --arm rate"}},
      {"MisspeltRun", {"rn", "example-2.6"}, {"'rn'", "did you mean run?"}},
      {"UnknownCommand", {"solve"}, {"unknown command 'solve'"}},
      {"FlagFollowedByFlag",
       {"rates", "--q", "--xdot", "0.5,0"},
       {"--q: missing value", "the flag --xdot"},
       {"0.5,0"}},
      {"FlagAtTheEnd", goodRates({"--lambda"}), {"--lambda: missing value"}},
      {"RunFlagFollowedByFlag",
       {"run", "example-2.6", "--steps", "--json"},
       {"--steps: missing value", "--json"}},
      {"MisspeltFlag", goodRates({"--lamda", "0.1"}), {"--lamda", "did you mean --lambda?"}},
      {"StrayValuesInOrder", goodRates({"0.5", "0.7"}), {"'0.5' not expected", "1 more"}},
      {"FlagGivenTwice", goodRates({"--q", "0,0,0"}), {"--q: given twice"}},
      {"FlagWithoutCommand", {"--json"}, {"'--json' not expected"}},
      // Item 9: the scenario format's magnitude limit on every numeric flag.
      {"HugeLambda", goodRates({"--lambda", "1e155"}), {"--lambda", "'1e155'", "magnitude"}},
      {"HugeMainWeights",
       goodRates({"--method", "config", "--we", "1e308,1e308"}),
       {"--we", "item 1", "magnitude"},
       {"W_v"}},
      {"HugeDampingWeights",
       goodRates({"--method", "config", "--wv", "1,1,1e13"}),
       {"--wv", "item 3", "magnitude"}},
      {"HugeJointPosition",
       {"rates", "--q", "2e12,0,0", "--xdot", "0.5,0"},
       {"--q", "item 1", "magnitude"}},
      {"HugeTaskRate",
       {"rates", "--q", "0,0,0", "--xdot", "0.5,-1e13"},
       {"--xdot", "item 2", "magnitude"}},
      {"HugeProduct",
       {"rates", "--q", "0,0,0", "--xdot", "1e7*1e7,0"},
       {"--xdot", "item 1", "magnitude"}},
      {"HugeSecondary",
       goodRates({"--method", "nullspace", "--v", "1e200,0,0"}),
       {"--v", "magnitude"}},
      {"HugeZdot",
       goodRates({"--method", "config", "--extra", "orientation", "--zdot", "-1e100"}),
       {"--zdot", "magnitude"}},
      {"HugeTaskWeight",
       goodRates({"--method", "config", "--extra", "orientation", "--wc", "1e20"}),
       {"--wc", "magnitude"}},
      // A path's K_p dt at or past the integrator's stability bound, from the file or the flags.
      {"PathGainPastEulersBound",
       {"run", "{dir}/gain.json"},
       {"trajectory.path_gain", "K_p\u00b7\u0394t = 100 \u2265 2", "lower path_gain or raise N"}},
      {"PathGainPastRk4sBound",
       {"run", "{dir}/gain-rk4-past.json"},
       {"trajectory.path_gain", "K_p\u00b7\u0394t = 2.9 \u2265 2.78529"}},
      {"IntegratorMakesTheGainUnstable",
       {"run", "{dir}/gain-rk4.json", "--integrator", "euler"},
       {"--integrator", "K_p\u00b7\u0394t = 2.5 \u2265 2"}},
      {"StepsMakeTheGainUnstable",
       {"run", "cyclic-repeatability", "--steps", "100"},
       {"--steps", "K_p\u00b7\u0394t = 2.5 \u2265 2"}},
      // A limit buffer wider than half its two-sided range.
      {"BufferOverHalfTheRange",
       {"run", "{dir}/buffer.json"},
       {"arm.joints[2].limits.buffer", "more than half the range 0.2"}},
      {"ScenarioEmpty", {"run", ""}, {"scenario", "an empty value"}, {"no such file"}},
      {"ScenarioBlank", {"run", "  "}, {"scenario", "'  '", "only blanks"}, {"no such"}},
      {"LessonScenarioEmpty", {"lesson", ""}, {"scenario", "an empty value"}, {"no such file"}},
      // The classic mistakes, kept in the corpus so that every class is checked the same way.
      {"TooFewJointValues", {"rates", "--q", "0.25,0.2", "--xdot", "0.5,0"}, {"--q", "expected 3"}},
      {"NotANumber", {"rates", "--q", "0.25,abc,1", "--xdot", "0.5,0"}, {"--q", "not a number"}},
      {"NaNTypedIn", {"rates", "--q", "nan,0,0", "--xdot", "0.5,0"}, {"--q", "finite"}},
      {"InfinityTypedIn", {"rates", "--q", "0,0,0", "--xdot", "-inf,0"}, {"--xdot", "finite"}},
      {"Overflow", {"rates", "--q", "0,0,0", "--xdot", "1e999,0"}, {"--xdot", "out of range"}},
      {"DivisionByZero", {"rates", "--q", "0,pi/0,0", "--xdot", "0.5,0"}, {"--q", "zero"}},
      {"MissingQ", {"rates", "--xdot", "0.5,0"}, {"--q", "required"}},
      {"UnknownArm", goodRates({"--arm", "RRR"}), {"--arm", "unknown arm"}},
      {"UnknownIntegrator",
       {"run", "example-2.6", "--integrator", "midpoint"},
       {"--integrator", "midpoint"}},
      {"MissingScenario", {"run"}, {"scenario"}},
      {"UnknownScenario", {"run", "no-such-scenario"}, {"no such scenario"}},
      {"ControlCharacters", goodRates({"--method", "dls\n\x1b[2J"}), {"--method", "\\x0a"}},
      // check: the exercise and the answer are named.
      {"UnknownExercise", {"check", "problem-9.9", "--answer", "1"}, {"problem-9.9", "exercises"}},
      {"AnswerMissing", {"check", "problem-2.2a"}, {"--answer"}},
      {"AnswerCount", {"check", "problem-2.2a", "--answer", "1,2"}, {"--answer", "3 numbers"}},
      {"AnswerEmpty", {"check", "problem-2.2a", "--answer", " "}, {"--answer", "empty"}},
      {"AnswerWord", {"check", "problem-2.2a", "--answer", "1,x,2"}, {"--answer", "item 2"}},
      {"JacobianUnknownName",
       {"check", "problem-2.1b", "--answer", "q4,0,0;0,0,0"},
       {"--answer", "unknown variable q4"}},
      {"JacobianSyntax",
       {"check", "problem-2.1b", "--answer", "sin(q1)),0,0;0,0,0"},
       {"--answer", "row 1, column 1"}},
      {"JacobianLongAnswer",
       {"check", "problem-2.1b", "--answer", kLongWord + ",0,0;0,0,0"},
       {"--answer", "unknown variable"}},
  };
}

class BadInputCorpus : public ::testing::TestWithParam<CorpusCase> {
 protected:
  static void SetUpTestSuite() { files_ = std::make_unique<CorpusFiles>(); }
  static void TearDownTestSuite() { files_.reset(); }

  static std::vector<std::string> expand(std::vector<std::string> args) {
    for (std::string& arg : args)
      if (const std::size_t at = arg.find("{dir}"); at != std::string::npos)
        arg.replace(at, 5, files_->path());
    return args;
  }

  static std::unique_ptr<CorpusFiles> files_;
};

std::unique_ptr<CorpusFiles> BadInputCorpus::files_;

// "inf" or "nan" as a word of its own, in any case.
bool mentionsNonFinite(const std::string& text) {
  std::string lower = text;
  for (char& c : lower)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const auto isLetter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  for (const std::string word : {"inf", "nan"})
    for (std::size_t at = lower.find(word); at != std::string::npos;
         at = lower.find(word, at + 1)) {
      const bool start = at == 0 || !isLetter(lower[at - 1]);
      const bool end = at + 3 == lower.size() || !isLetter(lower[at + 3]);
      if (start && end)
        return true;
    }
  return false;
}

TEST_P(BadInputCorpus, ExitsWithTwoAndOneShortLineNamingTheFlagOrField) {
  const CorpusCase& corpusCase = GetParam();
  for (const bool json : {false, true}) {
    std::vector<std::string> args = expand(corpusCase.args);
    if (json && !args.empty() && (args.front() == "rates" || args.front() == "run"))
      args.push_back("--json");
    const CliRun run = runCliArgs(args);
    EXPECT_EQ(run.exitCode, 2) << run.err;
    EXPECT_EQ(lineCount(run.err), 1) << run.err;
    EXPECT_LT(run.err.size(), kMaxMessageLength) << run.err;
    EXPECT_EQ(run.err.rfind("redundancy-cli: ", 0), 0u) << run.err;
    for (const std::string& part : corpusCase.present)
      EXPECT_NE(run.err.find(part), std::string::npos) << "missing '" << part << "' in " << run.err;
    for (const std::string& part : corpusCase.absent)
      EXPECT_EQ(run.err.find(part), std::string::npos) << "'" << part << "' in " << run.err;
    EXPECT_TRUE(run.out.empty()) << "nothing is computed from bad input:\n" << run.out;
    EXPECT_FALSE(mentionsNonFinite(run.out)) << run.out;
  }
}

INSTANTIATE_TEST_SUITE_P(Cli, BadInputCorpus, ::testing::ValuesIn(corpus()),
                         [](const ::testing::TestParamInfo<CorpusCase>& info) {
                           return info.param.label;
                         });

}  // namespace
}  // namespace redlab::cli::testing
