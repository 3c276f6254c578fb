// The scenario reader's messages stay one short line however hostile the file: nesting is
// capped, long paths and tokens are shortened in the middle, and integers print in full.

#include <gtest/gtest.h>

#include <string>

#include "redlab/scenario/scenario.h"

namespace redlab {
namespace {

constexpr const char* kHead =
    R"({"version": 1, "name": "limits", "arm": "PRR", "initial_posture": [0, 0.5, 0.5],
        "target": [1.25, 0.25], "method": {"name": "dls"})";

ScenarioError errorOf(const std::string& text) {
  try {
    parseScenario(text, "limits.json");
  } catch (const ScenarioError& error) {
    return error;
  }
  ADD_FAILURE() << "accepted: " << text.substr(0, 200);
  return ScenarioError("", "", "");
}

TEST(ScenarioReaderLimits, NestingIsCappedWithAPosition) {
  for (const std::string& text :
       {"{\"a\": " + std::string(100000, '[') + std::string(100000, ']') + "}",
        "{\"a\": " + std::string(100000, '['), std::string(50000, '[') + "1",
        "{\"a\": " + std::string(40, '[') + "{\"b\": {\"c\": 1}}" + std::string(40, ']') + "}"}) {
    const ScenarioError error = errorOf(text);
    EXPECT_NE(error.problem().find("nested more than 32 levels"), std::string::npos)
        << error.what();
    EXPECT_EQ(error.line(), 1);
    EXPECT_GT(error.column(), 30);
    EXPECT_LT(std::string(error.what()).size(), 300u) << error.what();
  }
  // 32 levels are still read (and then refused for what they are, not for their depth).
  const ScenarioError shallow =
      errorOf("{\"a\": " + std::string(31, '[') + std::string(31, ']') + "}");
  EXPECT_EQ(shallow.problem().find("nested"), std::string::npos) << shallow.what();
}

TEST(ScenarioReaderLimits, TheDeepPathIsShortenedInTheMiddle) {
  std::string text = "{";
  for (int i = 0; i < 40; ++i)
    text += "\"level" + std::to_string(i) + std::string(30, 'k') + "\": {";
  const ScenarioError error = errorOf(text);
  EXPECT_EQ(error.field().rfind("level0kkk", 0), 0u) << error.field();
  EXPECT_NE(error.field().find("..."), std::string::npos) << error.field();
  EXPECT_LE(error.field().size(), 100u) << error.field();
}

TEST(ScenarioReaderLimits, SyntaxErrorsDeepDownStayShort) {
  // 30 levels of objects with long keys, then a syntax error.
  std::string text = "{";
  for (int i = 0; i < 30; ++i)
    text += "\"" + std::string(200, 'k') + std::to_string(i) + "\": {";
  text += ",";
  const ScenarioError error = errorOf(text);
  EXPECT_NE(error.problem().find("invalid JSON"), std::string::npos) << error.what();
  EXPECT_LT(std::string(error.what()).size(), 300u) << error.what();
}

TEST(ScenarioReaderLimits, LongTokensAreShortenedInTheMiddle) {
  const ScenarioError digits = errorOf(std::string(kHead) + R"(, "trajectory": {"period": )" +
                                       std::string(5000, '9') + "}}");
  EXPECT_EQ(digits.field(), "trajectory.period");
  EXPECT_LT(std::string(digits.what()).size(), 300u) << digits.what();
  EXPECT_NE(digits.problem().find("99...99"), std::string::npos) << digits.problem();

  const ScenarioError key =
      errorOf(std::string(kHead) + ", \"" + std::string(5000, 'k') + "x\": 1}");
  EXPECT_LT(std::string(key.what()).size(), 300u) << key.what();
  EXPECT_NE(key.field().find("..."), std::string::npos) << key.field();
  EXPECT_EQ(key.field().back(), 'x') << key.field();
}

TEST(ScenarioReaderLimits, IntegersArePrintedAsGiven) {
  const ScenarioError tooMany =
      errorOf(std::string(kHead) + R"(, "trajectory": {"intervals": 10000001}})");
  EXPECT_EQ(tooMany.field(), "trajectory.intervals");
  EXPECT_EQ(tooMany.problem(), "must be from 1 to 10000000, got 10000001");
  const ScenarioError fraction =
      errorOf(std::string(kHead) + R"(, "trajectory": {"intervals": 1000.5}})");
  EXPECT_EQ(fraction.problem(), "expected a whole number, got 1000.5");
  const ScenarioError huge =
      errorOf(std::string(kHead) + R"(, "trajectory": {"intervals": 123456789012345}})");
  EXPECT_NE(huge.problem().find("got 123456789012345"), std::string::npos) << huge.problem();
}

TEST(ScenarioReaderLimits, ExponentIntervalsAreWholeNumbers) {
  const Scenario scenario =
      parseScenario(std::string(kHead) + R"(, "trajectory": {"intervals": 1e3}})", "n.json");
  EXPECT_EQ(scenario.plan.intervals, 1000);
}

}  // namespace
}  // namespace redlab
