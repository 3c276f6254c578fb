#include "cli/list_parsing.h"

#include <vector>

#include "cli/input_error.h"
#include "cli/matrix_format.h"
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

std::string describeItem(std::size_t index, const std::string& item, const NumberParse& parse) {
  std::string description = "item " + std::to_string(index + 1);
  if (parse.quoteText)
    description += " '" + item + "'";
  return description + " " + parse.problem;
}

}  // namespace

double parseNumber(const std::string& flag, const std::string& text) {
  const NumberParse parse = parseNumberExpression(text);
  if (!parse.value) {
    const std::string quoted = parse.quoteText ? "'" + text + "' " : std::string("the value ");
    throw InputError(flag, quoted + parse.problem);
  }
  return *parse.value;
}

Eigen::VectorXd parseNumberList(const std::string& flag, const std::string& text) {
  if (text.find_first_not_of(" \t") == std::string::npos)
    throw InputError(flag, "the list is empty (give comma-separated numbers, e.g. 0.5,0)");
  const std::vector<std::string> items = splitAtCommas(text);
  Eigen::VectorXd values(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    const NumberParse parse = parseNumberExpression(items[i]);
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
