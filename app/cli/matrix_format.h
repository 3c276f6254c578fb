#pragma once
/// \file
/// Numbers, vectors and matrices as the book prints them: fixed point with 4 decimals.

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace redlab::cli {

/// The book's precision.
constexpr int kBookDecimals = 4;

/// Shortest readable form (up to 6 significant digits), for messages.
std::string formatNumber(double value);

/// Fixed point. A value that rounds to zero prints without a sign (0.0000, not -0.0000), as
/// in the book. Non-finite values print as inf, -inf or "undefined", never as NaN.
std::string formatFixed(double value, int decimals = kBookDecimals);

/// Entries separated by ", ", each with formatFixed().
std::string formatList(const Eigen::VectorXd& values);

/// Writes "name =" and one bracketed, column-aligned line per row:
///   J_e =
///     [ 1.0000  -0.6124  -0.4830 ]
///     [ 0.0000   0.6124   0.1294 ]
void writeMatrix(std::ostream& out, const std::string& name, const Eigen::MatrixXd& matrix);

/// Writes one aligned line per entry, "  <prefix><i><suffix> = <value> <unit>" (i from 1),
/// e.g. "  q2-dot =  0.0319 rad/s". `units` has one entry per value.
void writeNumberedVector(std::ostream& out, const std::string& prefix, const std::string& suffix,
                         const Eigen::VectorXd& values, const std::vector<std::string>& units);

}  // namespace redlab::cli
