// What redundancy-cli prints at the edges: a run that diverges exits 3 with the step and the
// cause and prints neither inf nor a runaway number; a rank-deficient condition number reads as
// the JSON's null does; bytes that are not UTF-8 in a path or a file leave the JSON valid (one
// U+FFFD each); control characters of a title reach the terminal as \xHH.

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_runner.h"
#include "redlab/scenario/scenario.h"
#include "redlab/text/printable_text.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

std::size_t replacementCount(const std::string& text) {
  std::size_t count = 0;
  for (std::size_t at = text.find(kReplacementCharacter); at != std::string::npos;
       at = text.find(kReplacementCharacter, at + 1))
    ++count;
  return count;
}

// A byte a terminal would act on: C0 other than line feed and tab, DEL, or a C1 character.
bool reachesTerminalRaw(const std::string& text) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char byte = static_cast<unsigned char>(text[i]);
    if (byte == '\n' || byte == '\t')
      continue;
    if (byte < 0x20 || byte == 0x7f)
      return true;
    if (byte == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F)
      return true;
  }
  return false;
}

std::size_t longestLine(const std::string& text) {
  std::istringstream lines(text);
  std::size_t longest = 0;
  for (std::string line; std::getline(lines, line);)
    longest = std::max(longest, line.size());
  return longest;
}

bool saysInfOrNan(const std::string& text) {
  for (const char* word : {"inf", "nan", "Inf", "NaN", "INF", "NAN"}) {
    const std::string w = word;
    for (std::size_t at = text.find(w); at != std::string::npos; at = text.find(w, at + 1)) {
      const auto letter = [&](std::size_t i) {
        return i < text.size() && std::isalpha(static_cast<unsigned char>(text[i])) != 0;
      };
      if ((at == 0 || !letter(at - 1)) && !letter(at + w.size()))
        return true;
    }
  }
  return false;
}

// A slide pushed far out, where no exercise goes: the first step passes the divergence bound.
constexpr const char* kFarSlide = R"({"version": 1, "name": "far", "arm": "PRR",
    "initial_posture": [1e11, 0.5, 0.5], "target": [1.25, 0.25], "method": {"name": "dls"}})";

// ESC ] 0 ; ... BEL retitles an xterm, ESC [ 2 J clears it, U+009B is CSI in one character.
constexpr const char* kHostileText = R"(Evil\u001b]0;pwned\u0007 \u001b[2J \u009b2J bell\u0007)";

std::string hostileScene() {
  return std::string(R"({"version": 1, "name": "hostile", "title": ")") + kHostileText +
         R"(", "description": ")" + kHostileText +
         R"(", "arm": "PRR", "initial_posture": [0, 0.5, 0.5], "target": [1.25, 0.25],
         "method": {"name": "dls"}})";
}

TEST(EdgeOutput, ADivergedRunExitsThreeWithTheStepTheCauseAndShortLines) {
  const TempDirectory directory;
  const std::string file = directory.write("far.json", kFarSlide);
  const CliRun text = runCliArgs({"run", file});
  EXPECT_EQ(text.exitCode, 3) << text.err;
  EXPECT_EQ(text.err.rfind("redundancy-cli: the run diverged at step 1: |q1| = ", 0), 0u)
      << text.err;
  EXPECT_NE(text.err.find(" m passed the bound 1e+06"), std::string::npos) << text.err;
  EXPECT_EQ(lineCount(text.err), 1);
  EXPECT_NE(text.out.find("Reached:"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find(" no: the run diverged at step 1: |q1| = "), std::string::npos)
      << text.out;
  EXPECT_NE(text.out.find("q1 = 1.0000e+11 m"), std::string::npos) << text.out;
  EXPECT_FALSE(saysInfOrNan(text.out)) << text.out;
  EXPECT_LT(longestLine(text.out), 200u) << text.out;

  const CliRun json = runCliArgs({"run", file, "--json"});
  EXPECT_EQ(json.exitCode, 3) << json.err;
  const nlohmann::json report = nlohmann::json::parse(json.out);
  EXPECT_TRUE(report["failed"].get<bool>());
  EXPECT_EQ(report["message"].get<std::string>().rfind("diverged at step 1: ", 0), 0u);
  EXPECT_FALSE(saysInfOrNan(json.out));
  EXPECT_LT(longestLine(json.out), 200u);
}

TEST(EdgeOutput, AGainTheFileMayHaveIsRefusedOnlyWhereTheFlagsMakeItUnstable) {
  // The shipped circle has K_p = 10 1/s, T = 25 s: N = 100 gives K_p dt = 2.5, past Euler's
  // bound of 2 and inside RK4's of about 2.785.
  const CliRun euler = runCliLine("run cyclic-repeatability --steps 100");
  EXPECT_EQ(euler.exitCode, 2);
  EXPECT_EQ(
      euler.err,
      "redundancy-cli: --steps: K_p\u00b7\u0394t = 2.5 \u2265 2; lower path_gain or raise N\n");
  EXPECT_TRUE(euler.out.empty());
  const CliRun rk4 = runCliLine("run cyclic-repeatability --steps 100 --integrator rk4");
  EXPECT_NE(rk4.exitCode, 2) << rk4.err;
  EXPECT_EQ(rk4.err.find("K_p"), std::string::npos) << rk4.err;
  EXPECT_FALSE(saysInfOrNan(rk4.out)) << rk4.out;
}

TEST(EdgeOutput, ARankDeficientConditionNumberIsUndefinedAsJsonHasNull) {
  // Example 2.2 (b)'s posture: q2 = pi/2, q3 = 0 leaves J_e with rank 1.
  const CliRun text = runCliLine("rates --q 0.25,pi/2,0 --xdot 0.5,0 --method dls");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_NE(text.out.find("J_e: rank 1, "), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("condition number undefined (J_e is rank-deficient)"), std::string::npos)
      << text.out;
  EXPECT_FALSE(saysInfOrNan(text.out)) << text.out;
  const CliRun json = runCliLine("rates --q 0.25,pi/2,0 --xdot 0.5,0 --method dls --json");
  ASSERT_EQ(json.exitCode, 0) << json.err;
  EXPECT_TRUE(nlohmann::json::parse(json.out)["condition_number"].is_null());
}

TEST(EdgeOutput, APathThatIsNotUtf8LeavesTheJsonValid) {
  const TempDirectory directory;
  const std::string file = directory.file("bad\xff\xfe.json");
  std::filesystem::copy_file(findScenario("example-2.6"), file);
  const CliRun json = runCliArgs({"run", file, "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  EXPECT_TRUE(isValidUtf8(json.out));
  const nlohmann::json report = nlohmann::json::parse(json.out);
  EXPECT_EQ(replacementCount(report["source"].get<std::string>()), 2u);
  const CliRun text = runCliArgs({"run", file});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_TRUE(isValidUtf8(text.out));
  // Wherever the path is printed, its two bad bytes are two U+FFFD.
  EXPECT_NE(text.out.find("bad\xEF\xBF\xBD\xEF\xBF\xBD.json"), std::string::npos) << text.out;
  EXPECT_EQ(replacementCount(text.out) % 2, 0u) << text.out;
  // A path of bad bytes that names no file: one valid line on stderr.
  const CliRun missing = runCliArgs({"run", directory.file("gone\xff.json")});
  EXPECT_EQ(missing.exitCode, 2);
  EXPECT_TRUE(isValidUtf8(missing.err)) << missing.err;
  EXPECT_EQ(lineCount(missing.err), 1);
}

// REDLAB_SCENARIOS names the test's own directory; the previous value comes back afterwards.
class EdgeScenarioDirectory : public ::testing::Test {
 protected:
  void SetUp() override {
    if (const char* value = std::getenv("REDLAB_SCENARIOS"))
      saved_ = value;
    ::setenv("REDLAB_SCENARIOS", directory_.path().c_str(), 1);
  }
  void TearDown() override {
    if (saved_)
      ::setenv("REDLAB_SCENARIOS", saved_->c_str(), 1);
    else
      ::unsetenv("REDLAB_SCENARIOS");
  }
  TempDirectory directory_;
  std::optional<std::string> saved_;
};

TEST_F(EdgeScenarioDirectory, ExamplesListFilesWithBadBytesAsValidJson) {
  directory_.write("name\xff.json", R"({"version": 1, "name": "mine", "title": "Mine",
      "arm": "PRR", "initial_posture": [0, 0.5, 0.5], "target": [1, 0.5],
      "method": {"name": "dls"}})");
  // A title with a raw byte that is not UTF-8: the file does not load, and says why.
  directory_.write("broken.json", R"({"version": 1, "name": "broken", "title": "caf)"
                                  "\xe9"
                                  R"(", "arm": "PRR"})");
  const CliRun json = runCliLine("examples --json");
  ASSERT_EQ(json.exitCode, 0) << json.err;
  EXPECT_TRUE(isValidUtf8(json.out));
  const nlohmann::json list = nlohmann::json::parse(json.out);
  ASSERT_EQ(list.size(), 2u) << json.out;
  EXPECT_EQ(list[0]["name"], "broken");
  EXPECT_TRUE(list[0].contains("error"));
  EXPECT_TRUE(isValidUtf8(list[0]["error"].get<std::string>()));
  EXPECT_EQ(replacementCount(list[1]["name"].get<std::string>()), 1u);
  EXPECT_FALSE(list[1].contains("error")) << list[1];
  const CliRun text = runCliLine("examples");
  ASSERT_EQ(text.exitCode, 0) << text.err;
  EXPECT_TRUE(isValidUtf8(text.out));
  EXPECT_FALSE(reachesTerminalRaw(text.out));
  // Run by its path, the broken file is bad input with one valid line.
  const CliRun broken = runCliArgs({"run", directory_.file("broken.json")});
  EXPECT_EQ(broken.exitCode, 2);
  EXPECT_TRUE(isValidUtf8(broken.err)) << broken.err;
  EXPECT_EQ(lineCount(broken.err), 1);
}

TEST_F(EdgeScenarioDirectory, ControlCharactersOfATitleReachTheTerminalEscaped) {
  directory_.write("hostile.json", hostileScene());
  const std::string decoded = loadScenarioFile(findScenario("hostile")).title;
  ASSERT_NE(decoded.find('\x1b'), std::string::npos) << "the file's escapes are read";
  for (const std::string& line : {std::string("run hostile"), std::string("examples")}) {
    const CliRun text = runCliLine(line);
    ASSERT_EQ(text.exitCode, 0) << line << "\n" << text.err;
    EXPECT_FALSE(reachesTerminalRaw(text.out)) << line;
    EXPECT_NE(text.out.find("Evil\\x1b]0;pwned\\x07 \\x1b[2J \\xc2\\x9b2J bell\\x07"),
              std::string::npos)
        << line << "\n"
        << text.out;
  }
  // JSON escapes them itself (\u001b), so a script reads the title as the file has it.
  for (const std::string& line :
       {std::string("run hostile --json"), std::string("examples --json")}) {
    const CliRun json = runCliLine(line);
    ASSERT_EQ(json.exitCode, 0) << line << "\n" << json.err;
    EXPECT_FALSE(reachesTerminalRaw(json.out)) << line;
    nlohmann::json parsed = nlohmann::json::parse(json.out);
    if (parsed.is_array())
      parsed = parsed[0];
    EXPECT_EQ(parsed["title"].get<std::string>(), decoded) << line;
  }
}

}  // namespace
}  // namespace redlab::cli::testing
