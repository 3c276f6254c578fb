#include "redlab/text/number_format.h"

#include <charconv>
#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>

namespace redlab {
namespace {

// JSON writes such a value as null; text says the same in a word, never "inf" or "nan".
std::string formatNonFinite(double) {
  return "undefined";
}

// The classic locale, so that a desktop session in a decimal-comma language still prints
// 0.4466 (Qt sets the C locale from the environment).
std::ostringstream classicStream() {
  std::ostringstream text;
  text.imbue(std::locale::classic());
  return text;
}

}  // namespace

std::string formatFixed(double value, int decimals) {
  if (!std::isfinite(value))
    return formatNonFinite(value);
  std::ostringstream text = classicStream();
  if (std::abs(value) >= kLargestFixedMagnitude)
    text << std::scientific;  // 1.2346e+07; fixed point would print every digit of 1e300
  else
    text << std::fixed;
  text << std::setprecision(decimals) << value;
  std::string printed = text.str();
  // -0.00004 and -0.0 print as "-0.0000"; only digits 0 after the sign means no sign.
  if (printed[0] == '-' && printed.find_first_not_of("-0.") == std::string::npos)
    printed.erase(0, 1);
  return printed;
}

std::string formatNumber(double value) {
  if (!std::isfinite(value))
    return formatNonFinite(value);
  std::ostringstream text = classicStream();
  text << value;
  return text.str();
}

std::string formatShortest(double value) {
  if (!std::isfinite(value))
    return formatNonFinite(value);
  std::string printed;
  for (int digits = 1; digits <= 17; ++digits) {
    std::ostringstream text = classicStream();
    text << std::setprecision(digits) << value;
    printed = text.str();
    // from_chars reads with a '.' in every locale, as the stream wrote it; strtod would not.
    double readBack = 0.0;
    std::from_chars(printed.data(), printed.data() + printed.size(), readBack);
    if (readBack == value)
      break;
  }
  return printed;
}

}  // namespace redlab
