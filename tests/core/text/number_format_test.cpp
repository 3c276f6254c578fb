// Numbers as the book prints them (number_format.h): 4 decimals, no sign on a zero, words for
// the non-finite values, and a decimal point whatever the locale.

#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <locale>
#include <sstream>
#include <stdexcept>
#include <string>

#include "redlab/text/number_format.h"

namespace redlab {
namespace {

TEST(NumberFormat, FixedPointHasTheBooksFourDecimals) {
  EXPECT_EQ(kBookDecimals, 4);
  EXPECT_EQ(formatFixed(0.44656), "0.4466");
  EXPECT_EQ(formatFixed(-0.15114), "-0.1511");
  EXPECT_EQ(formatFixed(12.5), "12.5000");
  EXPECT_EQ(formatFixed(2.0 / 3.0, 2), "0.67");
  EXPECT_EQ(formatFixed(-1.0, 0), "-1");
}

TEST(NumberFormat, AZeroHasNoSign) {
  // A rounded-away negative reads as a sign error in a homework answer.
  for (double zero : {0.0, -0.0, -0.00001, -0.000049, 0.00004})
    EXPECT_EQ(formatFixed(zero), "0.0000") << zero;
  EXPECT_EQ(formatFixed(-0.00006), "-0.0001");
}

TEST(NumberFormat, NonFiniteValuesAreOneWordAsJsonHasNull) {
  // A report never prints inf or nan: a rank-deficient condition number is "undefined" in text
  // as it is null in JSON.
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (double value : {inf, -inf, nan}) {
    EXPECT_EQ(formatFixed(value), "undefined");
    EXPECT_EQ(formatNumber(value), "undefined");
    EXPECT_EQ(formatShortest(value), "undefined");
  }
}

TEST(NumberFormat, HugeValuesAreScientificSoNoLineRunsAway) {
  EXPECT_EQ(formatFixed(999999.5), "999999.5000") << "below the bound: fixed point";
  EXPECT_EQ(formatFixed(kLargestFixedMagnitude), "1.0000e+06");
  EXPECT_EQ(formatFixed(-12345678.9), "-1.2346e+07");
  EXPECT_EQ(formatFixed(1e300), "1.0000e+300");
  EXPECT_EQ(formatFixed(1e300, 2), "1.00e+300");
  // Every magnitude up to the largest double stays a short word.
  for (double value = 1.0; std::isfinite(value); value *= 10.0) {
    EXPECT_LE(formatFixed(value).size(), 12u) << value;
    EXPECT_LE(formatFixed(-value).size(), 13u) << value;
  }
  EXPECT_LE(formatFixed(std::numeric_limits<double>::max()).size(), 12u);
}

TEST(NumberFormat, ShortFormForMessages) {
  EXPECT_EQ(formatNumber(0.1), "0.1");
  EXPECT_EQ(formatNumber(0.0), "0");
  EXPECT_EQ(formatNumber(3.0), "3");
  EXPECT_EQ(formatNumber(1e-5), "1e-05");
  EXPECT_EQ(formatNumber(3.4353123456e-06), "3.43531e-06");
}

TEST(NumberFormat, ShortestFormReadsBackAsTheSameDouble) {
  EXPECT_EQ(formatShortest(0.1), "0.1");
  EXPECT_EQ(formatShortest(2.5), "2.5");
  EXPECT_EQ(formatShortest(-0.25), "-0.25");
  EXPECT_EQ(formatShortest(1e300), "1e+300");
  EXPECT_EQ(formatShortest(10000001.5), "10000001.5");
  EXPECT_EQ(formatShortest(1.0 / 3.0), "0.3333333333333333");
  EXPECT_EQ(formatShortest(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(formatShortest(std::numeric_limits<double>::quiet_NaN()), "undefined");
  EXPECT_EQ(formatShortest(-std::numeric_limits<double>::infinity()), "undefined");
}

// A decimal-comma locale made in the test, so that the check runs on every machine whatever
// locales it has installed.
struct DecimalComma : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(NumberFormat, DecimalPointInADecimalCommaLocale) {
  // A program (or a library it loads) may set the global C++ locale; the numbers must not
  // follow it.
  const std::locale saved;
  std::locale::global(std::locale(std::locale::classic(), new DecimalComma));
  std::ostringstream probe;
  probe << 1234.5;
  const std::string inLocale = probe.str();
  const std::string fixed = formatFixed(0.5);
  const std::string plain = formatNumber(0.25);
  std::locale::global(saved);
  ASSERT_EQ(inLocale, "1.234,5") << "the test locale is in force";
  EXPECT_EQ(fixed, "0.5000");
  EXPECT_EQ(plain, "0.25");
}

// The C library's locale: a Qt application sets LC_NUMERIC from the environment, and printf and
// strtod follow it. The check needs a German locale installed (see `locale -a`); where there is
// none, the C++ half below still runs, since the stream-based formatting reads the C++ locale.
TEST(NumberFormat, ShortestFormHasADecimalPointInAGermanLocale) {
  const std::string saved = std::setlocale(LC_NUMERIC, nullptr);
  const char* german = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "de_DE", "de_DE@euro", "German_Germany"})
    if (std::setlocale(LC_NUMERIC, name) != nullptr) {
      german = name;
      break;
    }
  if (german != nullptr) {
    char probe[16];
    std::snprintf(probe, sizeof probe, "%g", 2.5);
    const std::string inLocale = probe;
    const std::string shortest = formatShortest(2.5);
    const std::string small = formatShortest(1.25e-7);
    const std::string fixed = formatFixed(0.5);
    std::setlocale(LC_NUMERIC, saved.c_str());
    ASSERT_EQ(inLocale, "2,5") << german << " is in force";
    EXPECT_EQ(shortest, "2.5");
    EXPECT_EQ(small, "1.25e-07");
    EXPECT_EQ(fixed, "0.5000");
  } else {
    std::cout << "[          ] no German C locale installed; the C++ locale is checked\n";
  }
  const std::locale savedGlobal;
  std::locale::global(std::locale(std::locale::classic(), new DecimalComma));
  const std::string shortest = formatShortest(1234.5);
  std::locale::global(savedGlobal);
  EXPECT_EQ(shortest, "1234.5");
  EXPECT_NE(shortest.find('.'), std::string::npos);
}

}  // namespace
}  // namespace redlab
