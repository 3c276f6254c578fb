#pragma once
/// \file
/// Comma lists of numbers on the command line (--q 0.25,pi/12,pi/3) and the checks on them.
/// Every function throws InputError naming the flag, so the message says what to fix.

#include <string>

#include <Eigen/Core>

namespace redlab::cli {

/// One number by the core's readNumber() (redlab/text/number_parsing.h), e.g. the value of
/// --lambda; its message follows the flag.
double parseNumber(const std::string& flag, const std::string& text);

/// A comma-separated list of numbers by the core's readNumberList(); an empty list or an empty
/// item is an error.
Eigen::VectorXd parseNumberList(const std::string& flag, const std::string& text);

/// Throws unless `values` has `expected` entries. `perEntry` says what an entry stands for,
/// e.g. "one per joint of the PRR arm".
void requireCount(const std::string& flag, const Eigen::VectorXd& values, int expected,
                  const std::string& perEntry);

/// Throws at the first entry below zero.
void requireNonNegative(const std::string& flag, const Eigen::VectorXd& values);

/// Throws at the first entry that is not above zero.
void requirePositive(const std::string& flag, const Eigen::VectorXd& values);

}  // namespace redlab::cli
