#include "cli/list_parsing.h"

#include <utility>

#include "cli/input_error.h"
#include "redlab/text/number_format.h"
#include "redlab/text/number_parsing.h"

namespace redlab::cli {

double parseNumber(const std::string& flag, const std::string& text) {
  const NumberReading reading = readNumber(text);
  if (!reading.value)
    throw InputError(flag, reading.problem);
  return *reading.value;
}

Eigen::VectorXd parseNumberList(const std::string& flag, const std::string& text) {
  NumberListReading reading = readNumberList(text);
  if (!reading.ok())
    throw InputError(flag, reading.problem);
  return std::move(reading.values);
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
