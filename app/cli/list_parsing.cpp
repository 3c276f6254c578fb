#include "cli/list_parsing.h"

#include <cmath>
#include <vector>

#include "cli/input_error.h"
#include "cli/matrix_format.h"
#include "cli/message_text.h"
#include "cli/number_parsing.h"

namespace redlab::cli {
namespace {

std::vector<std::string> splitAtCommas(const std::string& text) {
  std::vector<std::string> items;
  std::string::size_type start = 0;
  while (true) {
    const std::string::size_type comma = text.find(',', start);
    items.push_back(text.substr(start, comma - start));
    if (comma == std::string::npos)
      return items;
    start = comma + 1;
  }
}

// The scenario format's magnitude limit, applied to every value a flag gives.
NumberParse withinMagnitude(NumberParse parse) {
  if (parse.value && std::abs(*parse.value) > kLargestInputMagnitude)
    return NumberParse{std::nullopt,
                       "exceeds " + formatNumber(kLargestInputMagnitude) +
                           " in magnitude, the limit of every number (as in scenario files)",
                       true};
  return parse;
}

std::string describeItem(std::size_t index, const std::string& item, const NumberParse& parse) {
  std::string description = "item " + std::to_string(index + 1);
  if (parse.quoteText && !item.empty())
    description += " " + quoteTyped(item);
  return description + " " + parse.problem;
}

}  // namespace

double parseNumber(const std::string& flag, const std::string& text) {
  const NumberParse parse = withinMagnitude(parseNumberExpression(text));
  if (!parse.value) {
    const std::string quoted =
        parse.quoteText && !text.empty() ? quoteTyped(text) + " " : std::string("the value ");
    throw InputError(flag, quoted + parse.problem);
  }
  return *parse.value;
}

Eigen::VectorXd parseNumberList(const std::string& flag, const std::string& text) {
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw InputError(flag, "the list is empty (give comma-separated numbers, e.g. 0.5,0)");
  const std::vector<std::string> items = splitAtCommas(text);
  // An item count far beyond any arm's joints is refused before each item is read, so that a
  // list of a million commas costs nothing and its message stays short.
  constexpr std::size_t kMostItems = 1000;
  if (items.size() > kMostItems)
    throw InputError(flag, "the list has " + std::to_string(items.size()) + " items; at most " +
                               std::to_string(kMostItems) + " are read");
  Eigen::VectorXd values(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const NumberParse parse = withinMagnitude(parseNumberExpression(items[i]));
    if (!parse.value)
      throw InputError(flag, describeItem(i, items[i], parse));
    values[static_cast<Eigen::Index>(i)] = *parse.value;
  }
  return values;
}

void requireCount(const std::string& flag, const Eigen::VectorXd& values, int expected,
                  const std::string& perEntry) {
  if (values.size() == expected)
    return;
  throw InputError(flag, "expected " + std::to_string(expected) +
                             (expected == 1 ? " value (" : " values (") + perEntry + "), got " +
                             std::to_string(values.size()));
}

void requireNonNegative(const std::string& flag, const Eigen::VectorXd& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (values[i] < 0.0)
      throw InputError(flag, "entry " + std::to_string(i + 1) + " is " + formatNumber(values[i]) +
                                 "; weights must be >= 0");
}

void requirePositive(const std::string& flag, const Eigen::VectorXd& values) {
  for (Eigen::Index i = 0; i < values.size(); ++i)
    if (!(values[i] > 0.0))
      throw InputError(flag, "entry " + std::to_string(i + 1) + " is " + formatNumber(values[i]) +
                                 "; weights must be > 0");
}

}  // namespace redlab::cli
