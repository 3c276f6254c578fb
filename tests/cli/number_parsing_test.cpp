// The small number grammar the CLI accepts: decimals and products/quotients with pi.

#include <gtest/gtest.h>

#include <cmath>

#include "cli/number_parsing.h"
#include "redlab/math_constants.h"

namespace redlab::cli {
namespace {

double valueOf(const char* text) {
  const NumberParse parse = parseNumberExpression(text);
  EXPECT_TRUE(parse.value.has_value()) << text << ": " << parse.problem;
  return parse.value.value_or(0.0);
}

TEST(NumberParsing, ReadsDecimals) {
  EXPECT_DOUBLE_EQ(valueOf("0.25"), 0.25);
  EXPECT_DOUBLE_EQ(valueOf("-0.5"), -0.5);
  EXPECT_DOUBLE_EQ(valueOf("+2"), 2.0);
  EXPECT_DOUBLE_EQ(valueOf(".5"), 0.5);
  EXPECT_DOUBLE_EQ(valueOf("5."), 5.0);
  EXPECT_DOUBLE_EQ(valueOf("1e-3"), 1e-3);
  EXPECT_DOUBLE_EQ(valueOf("2.5E+2"), 250.0);
  EXPECT_DOUBLE_EQ(valueOf(" 1 "), 1.0);
}

TEST(NumberParsing, ReadsAnglesAsTheBookWritesThem) {
  EXPECT_DOUBLE_EQ(valueOf("pi"), kPi);
  EXPECT_DOUBLE_EQ(valueOf("pi/12"), kPi / 12);
  EXPECT_DOUBLE_EQ(valueOf("-pi/2"), -kPi / 2);
  EXPECT_DOUBLE_EQ(valueOf("2*pi/3"), 2 * kPi / 3);
  EXPECT_DOUBLE_EQ(valueOf("3/4"), 0.75);
}

TEST(NumberParsing, RejectsEverythingElse) {
  for (const char* text : {"", " ", "abc", "2pi", "pi2", "pi/", "*2", "1.2.3", "1e", "1e+", "--1",
                           "- 1", "(pi)", "pi^2", "0x10", "1,5", "PI"}) {
    const NumberParse parse = parseNumberExpression(text);
    EXPECT_FALSE(parse.value.has_value()) << "'" << text << "'";
    EXPECT_FALSE(parse.problem.empty()) << "'" << text << "'";
  }
}

TEST(NumberParsing, RejectsNonFiniteValues) {
  for (const char* text :
       {"nan", "NaN", "-nan", "inf", "-Inf", "infinity", "1/0", "1e999", "1e200*1e200"}) {
    const NumberParse parse = parseNumberExpression(text);
    EXPECT_FALSE(parse.value.has_value()) << text;
  }
  // Echoing "nan" back would put the word into the output.
  EXPECT_FALSE(parseNumberExpression("nan").quoteText);
}

}  // namespace
}  // namespace redlab::cli
