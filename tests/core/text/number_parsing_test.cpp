// The one number syntax of every front end (number_parsing.h): decimals and products or
// quotients with pi, whole numbers by the scenario format's rule, comma lists, the magnitude
// limit, and the messages that name what is wrong.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "redlab/math_constants.h"
#include "redlab/text/message_text.h"
#include "redlab/text/number_parsing.h"

namespace redlab {
namespace {

double valueOf(const char* text) {
  const NumberParse parse = parseNumberExpression(text);
  EXPECT_TRUE(parse.value.has_value()) << text << ": " << parse.problem;
  return parse.value.value_or(0.0);
}

double wholeValue(const char* text) {
  const NumberParse parse = parseWholeNumber(text);
  EXPECT_TRUE(parse.value.has_value()) << text << ": " << parse.problem;
  return parse.value.value_or(-1.0);
}

TEST(NumberParsing, ReadsDecimals) {
  EXPECT_DOUBLE_EQ(valueOf("0.25"), 0.25);
  EXPECT_DOUBLE_EQ(valueOf("-0.5"), -0.5);
  EXPECT_DOUBLE_EQ(valueOf("+2"), 2.0);
  EXPECT_DOUBLE_EQ(valueOf(".5"), 0.5);
  EXPECT_DOUBLE_EQ(valueOf("5."), 5.0);
  EXPECT_DOUBLE_EQ(valueOf("1e-3"), 1e-3);
  EXPECT_DOUBLE_EQ(valueOf("-1e-3"), -1e-3);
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

TEST(WholeNumbers, AreDecimalWhateverTheirLeadingZeros) {
  EXPECT_EQ(wholeValue("10"), 10.0);
  EXPECT_EQ(wholeValue("010"), 10.0);  // CLI11 read this as octal 8
  EXPECT_EQ(wholeValue("+1000"), 1000.0);
  EXPECT_EQ(wholeValue("1e3"), 1000.0);  // CLI11 refused this although a file accepts it
  EXPECT_EQ(wholeValue("1000.0"), 1000.0);
  EXPECT_EQ(wholeValue("2.5e1"), 25.0);
  EXPECT_EQ(wholeValue(" 7 "), 7.0);
  EXPECT_EQ(wholeValue("-3"), -3.0);
}

TEST(WholeNumbers, RefuseOtherBasesFractionsAndWords) {
  for (const char* text : {"", " ", "0x10", "0X10", "0b1", "10.5", "1e-1", "pi", "2*3", "1e999",
                           "nan", "inf", "1,000", "10 steps", "--1", "1 000"}) {
    const NumberParse parse = parseWholeNumber(text);
    EXPECT_FALSE(parse.value.has_value()) << "'" << text << "'";
    EXPECT_FALSE(parse.problem.empty()) << "'" << text << "'";
  }
}

// The messages a field or a flag shows after its name: each quotes what was typed.
TEST(NumberReading, SaysWhatIsWrongWithTheText) {
  EXPECT_DOUBLE_EQ(readNumber("pi/2").value.value_or(0.0), kPi / 2);
  EXPECT_TRUE(readNumber("pi/2").problem.empty());
  EXPECT_EQ(readNumber("abc").problem,
            "'abc' is not a number (write e.g. 0.25, -1e-3, pi/12 or 2*pi/3)");
  EXPECT_EQ(readNumber("").problem, "the value is empty");
  EXPECT_EQ(readNumber("  ").problem, "the value is empty");
  EXPECT_EQ(readNumber("nan").problem, "the value is not a finite number");
  EXPECT_EQ(readNumber("1/0").problem, "'1/0' divides by zero");
  EXPECT_EQ(readNumber("1e999").problem, "'1e999' is out of range");
  EXPECT_EQ(readWholeNumber("2.5").problem, "'2.5' is not a whole number");
  EXPECT_EQ(readWholeNumber("1 000").problem,
            "'1 000' is not a decimal whole number (write e.g. 1000 or 1e3)");
  EXPECT_EQ(readWholeNumber("1e3").value.value_or(0.0), 1000.0);
}

// The scenario format's limit (message_text.h) holds for every typed number.
TEST(NumberReading, RefusesMagnitudesAboveTheFormatsLimit) {
  EXPECT_EQ(readNumber("1e12").value.value_or(0.0), kLargestInputMagnitude);
  EXPECT_EQ(readNumber("-1e12").value.value_or(0.0), -kLargestInputMagnitude);
  const std::string limit = "exceeds 1e+12 in magnitude, the limit of every number";
  EXPECT_NE(readNumber("1.000000001e12").problem.find("'1.000000001e12' " + limit),
            std::string::npos)
      << readNumber("1.000000001e12").problem;
  EXPECT_NE(readWholeNumber("-2e12").problem.find(limit), std::string::npos);
  EXPECT_NE(readNumberList("0,1e13").problem.find("item 2 '1e13' " + limit), std::string::npos)
      << readNumberList("0,1e13").problem;
  // An item is quoted as typed, spaces included, as the command line always quoted it.
  EXPECT_NE(readNumberList("0, 1e13").problem.find("item 2 ' 1e13' "), std::string::npos);
}

TEST(NumberListReading, ReadsCommaSeparatedExpressions) {
  const NumberListReading list = readNumberList("0.25, pi/12,2*pi/3 ");
  ASSERT_TRUE(list.ok()) << list.problem;
  ASSERT_EQ(list.values.size(), 3);
  EXPECT_DOUBLE_EQ(list.values[0], 0.25);
  EXPECT_DOUBLE_EQ(list.values[1], kPi / 12);
  EXPECT_DOUBLE_EQ(list.values[2], 2 * kPi / 3);
  EXPECT_EQ(readNumberList("-1e-3").values.size(), 1);
}

TEST(NumberListReading, NamesTheItemThatIsWrong) {
  EXPECT_EQ(readNumberList("0.25,abc,1").problem,
            "item 2 'abc' is not a number (write e.g. 0.25, -1e-3, pi/12 or 2*pi/3)");
  EXPECT_EQ(readNumberList("0.25,,1").problem, "item 2 is empty");
  EXPECT_EQ(readNumberList("0.25,0,1,").problem, "item 4 is empty");
  EXPECT_EQ(readNumberList("1,nan").problem, "item 2 is not a finite number");
  EXPECT_EQ(readNumberList(" \t").problem,
            "the list is empty (give comma-separated numbers, e.g. 0.5,0)");
  EXPECT_EQ(readNumberList(std::string(1500, ',')).problem,
            "the list has 1501 items; at most 1000 are read");
  EXPECT_FALSE(readNumberList("1 2").ok()) << "items are separated by commas only";
  EXPECT_EQ(readNumberList("1,x").values.size(), 0);
}

TEST(NumberReading, QuotesLongOrControlTextOnOneShortLine) {
  const std::string problem = readNumber(std::string(5000, '7') + "x").problem;
  EXPECT_LT(problem.size(), 120u) << problem;
  EXPECT_EQ(readNumber("a\nb").problem.rfind("'a\\x0ab' ", 0), 0u) << readNumber("a\nb").problem;
  EXPECT_EQ(quoteTyped(""), "an empty value");
}

TEST(NumberListReading, NumbersSeparatedBySpacesAskForCommas) {
  const std::string problem = readNumberList("0.1 0.1 0.1").problem;
  EXPECT_NE(problem.find("item 1 '0.1 0.1 0.1' holds 3 numbers: separate them with commas"),
            std::string::npos)
      << problem;
  // A word that is no number is reported as such, not as a missing comma.
  EXPECT_EQ(readNumberList("0.1 abc").problem.find("commas"), std::string::npos);
  EXPECT_EQ(readNumberList("1, 2").values.size(), 2);
}

}  // namespace
}  // namespace redlab
