#pragma once
/// \file
/// Vectors and matrices as the book prints them, for a terminal: every entry with
/// formatFixed() of the core (number_format.h), columns aligned.

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/text/number_format.h"

namespace redlab::cli {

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
