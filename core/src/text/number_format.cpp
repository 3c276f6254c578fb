#include "redlab/text/number_format.h"

#include <cmath>
#include <iomanip>
#include <locale>
#include <sstream>

namespace redlab {
namespace {

std::string formatNonFinite(double value) {
  if (std::isinf(value))
    return value > 0.0 ? "inf" : "-inf";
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
  text << std::fixed << std::setprecision(decimals) << value;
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

}  // namespace redlab
