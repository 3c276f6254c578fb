#include "redlab/text/number_parsing.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <system_error>
#include <utility>
#include <vector>

#include "redlab/math_constants.h"
#include "redlab/text/message_text.h"
#include "redlab/text/number_format.h"

namespace redlab {
namespace {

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

// Reads an unsigned decimal (digits, an optional fraction and exponent) at `pos` and advances
// past it. Neither "0x" nor a leading zero changes the base: a number is always decimal.
NumberParse readDecimal(std::string_view text, std::size_t& pos) {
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

// Reads "pi" or an unsigned decimal at `pos` and advances past it.
NumberParse readFactor(std::string_view text, std::size_t& pos) {
  if (text.substr(pos, 2) == "pi") {
    pos += 2;
    return NumberParse{kPi, {}, true};
  }
  return readDecimal(text, pos);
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

NumberParse parseWholeNumber(std::string_view text) {
  constexpr const char* kNotWhole = "is not a decimal whole number (write e.g. 1000 or 1e3)";
  text = trimmed(text);
  if (text.empty())
    return NumberParse{std::nullopt, "is empty", false};
  std::size_t pos = 0;
  const bool negative = text[pos] == '-';
  if (text[pos] == '+' || text[pos] == '-')
    ++pos;
  NumberParse parse = readDecimal(text, pos);
  if (!parse.value)
    return parse.problem == kNotANumber ? failure(kNotWhole) : parse;
  if (pos != text.size())
    return failure(kNotWhole);
  const double value = negative ? -*parse.value : *parse.value;
  if (value != std::floor(value))
    return failure("is not a whole number");
  return NumberParse{value, {}, true};
}

namespace {

// The scenario format's magnitude limit, applied to every value a user types.
NumberParse withinMagnitude(NumberParse parse) {
  if (parse.value && std::abs(*parse.value) > kLargestInputMagnitude)
    return NumberParse{std::nullopt,
                       "exceeds " + formatNumber(kLargestInputMagnitude) +
                           " in magnitude, the limit of every number (as in scenario files)",
                       true};
  return parse;
}

NumberReading reading(std::string_view text, const NumberParse& parse) {
  if (parse.value)
    return NumberReading{parse.value, {}};
  const std::string quoted =
      parse.quoteText && !text.empty() ? quoteTyped(text) + " " : std::string("the value ");
  return NumberReading{std::nullopt, quoted + parse.problem};
}

std::vector<std::string_view> splitAtCommas(std::string_view text) {
  std::vector<std::string_view> items;
  std::string_view::size_type start = 0;
  while (true) {
    const std::string_view::size_type comma = text.find(',', start);
    items.push_back(text.substr(start, comma - start));
    if (comma == std::string_view::npos)
      return items;
    start = comma + 1;
  }
}

// How many numbers an item holds when it is several separated by spaces ("0.1 0.1"), as the
// app's list fields once accepted; 0 when it is anything else.
std::size_t numbersSeparatedBySpaces(std::string_view item) {
  std::size_t count = 0;
  std::string_view::size_type at = item.find_first_not_of(" \t");
  while (at != std::string_view::npos) {
    const std::string_view::size_type end = item.find_first_of(" \t", at);
    if (!parseNumberExpression(item.substr(at, end - at)).value)
      return 0;
    ++count;
    at = end == std::string_view::npos ? end : item.find_first_not_of(" \t", end);
  }
  return count >= 2 ? count : 0;
}

std::string describeItem(std::size_t index, std::string_view item, const NumberParse& parse) {
  if (const std::size_t count = numbersSeparatedBySpaces(item))
    return "item " + std::to_string(index + 1) + " " + quoteTyped(item) + " holds " +
           std::to_string(count) + " numbers: separate them with commas (e.g. 0.1, 0.1)";
  std::string description = "item " + std::to_string(index + 1);
  if (parse.quoteText && !item.empty())
    description += " " + quoteTyped(item);
  return description + " " + parse.problem;
}

NumberListReading listProblem(std::string problem) {
  return NumberListReading{Eigen::VectorXd(), std::move(problem)};
}

}  // namespace

NumberReading readNumber(std::string_view text) {
  return reading(text, withinMagnitude(parseNumberExpression(text)));
}

NumberReading readWholeNumber(std::string_view text) {
  return reading(text, withinMagnitude(parseWholeNumber(text)));
}

NumberListReading readNumberList(std::string_view text) {
  if (text.find_first_not_of(" \t") == std::string_view::npos)
    return listProblem("the list is empty (give comma-separated numbers, e.g. 0.5,0)");
  const std::vector<std::string_view> items = splitAtCommas(text);
  // An item count far beyond any arm's joints is refused before each item is read, so that a
  // list of a million commas costs nothing and its message stays short.
  constexpr std::size_t kMostItems = 1000;
  if (items.size() > kMostItems)
    return listProblem("the list has " + std::to_string(items.size()) + " items; at most " +
                       std::to_string(kMostItems) + " are read");
  Eigen::VectorXd values(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const NumberParse parse = withinMagnitude(parseNumberExpression(items[i]));
    if (!parse.value)
      return listProblem(describeItem(i, items[i], parse));
    values[static_cast<Eigen::Index>(i)] = *parse.value;
  }
  return NumberListReading{std::move(values), {}};
}

}  // namespace redlab
