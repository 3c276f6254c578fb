#include "cli/number_parsing.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>

namespace redlab::cli {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr const char* kNotANumber = "is not a number (write e.g. 0.25, -1e-3, pi/12 or 2*pi/3)";

bool isDigit(char c) {
  return std::isdigit(static_cast<unsigned char>(c)) != 0;
}

std::string_view trimmed(std::string_view text) {
  const auto isSpace = [](char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; };
  while (!text.empty() && isSpace(text.front()))
    text.remove_prefix(1);
  while (!text.empty() && isSpace(text.back()))
    text.remove_suffix(1);
  return text;
}

// from_chars would accept these words; a user who types them gets a message about them.
bool namesNonFiniteValue(std::string_view text) {
  if (!text.empty() && (text.front() == '+' || text.front() == '-'))
    text.remove_prefix(1);
  std::string lower(text);
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return lower == "nan" || lower == "inf" || lower == "infinity";
}

std::size_t skipDigits(std::string_view text, std::size_t pos) {
  while (pos < text.size() && isDigit(text[pos]))
    ++pos;
  return pos;
}

NumberParse failure(std::string problem) {
  return NumberParse{std::nullopt, std::move(problem), true};
}

// Reads "pi" or an unsigned decimal at `pos` and advances past it.
NumberParse readFactor(std::string_view text, std::size_t& pos) {
  if (text.substr(pos, 2) == "pi") {
    pos += 2;
    return NumberParse{kPi, {}, true};
  }
  const std::size_t start = pos;
  std::size_t end = skipDigits(text, pos);
  bool hasDigits = end > start;
  if (end < text.size() && text[end] == '.') {
    const std::size_t fractionEnd = skipDigits(text, end + 1);
    hasDigits = hasDigits || fractionEnd > end + 1;
    end = fractionEnd;
  }
  if (!hasDigits)
    return failure(kNotANumber);
  if (end < text.size() && (text[end] == 'e' || text[end] == 'E')) {
    std::size_t exponent = end + 1;
    if (exponent < text.size() && (text[exponent] == '+' || text[exponent] == '-'))
      ++exponent;
    const std::size_t exponentEnd = skipDigits(text, exponent);
    if (exponentEnd == exponent)
      return failure(kNotANumber);
    end = exponentEnd;
  }
  double value = 0.0;
  const auto [last, error] = std::from_chars(text.data() + start, text.data() + end, value);
  if (error == std::errc::result_out_of_range)
    return failure("is out of range");
  if (error != std::errc() || last != text.data() + end)
    return failure(kNotANumber);
  pos = end;
  return NumberParse{value, {}, true};
}

}  // namespace

NumberParse parseNumberExpression(std::string_view text) {
  text = trimmed(text);
  if (text.empty())
    return NumberParse{std::nullopt, "is empty", false};
  if (namesNonFiniteValue(text))
    return NumberParse{std::nullopt, "is not a finite number", false};
  std::size_t pos = 0;
  double sign = 1.0;
  if (text[pos] == '+' || text[pos] == '-') {
    sign = text[pos] == '-' ? -1.0 : 1.0;
    ++pos;
  }
  NumberParse first = readFactor(text, pos);
  if (!first.value)
    return first;
  double value = *first.value;
  while (pos < text.size()) {
    const char op = text[pos];
    if (op != '*' && op != '/')
      return failure(kNotANumber);
    ++pos;
    NumberParse factor = readFactor(text, pos);
    if (!factor.value)
      return factor;
    if (op == '/' && *factor.value == 0.0)
      return failure("divides by zero");
    value = op == '*' ? value * *factor.value : value / *factor.value;
  }
  value *= sign;
  if (!std::isfinite(value))
    return failure("is out of range");
  return NumberParse{value, {}, true};
}

}  // namespace redlab::cli
