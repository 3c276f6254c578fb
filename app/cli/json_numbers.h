#pragma once
/// \file
/// Numbers for the JSON reports. JSON has no infinity or NaN, so such values become null.

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace redlab::cli {

/// Keys keep the order they are written in, so each report puts its answer first.
using OrderedJson = nlohmann::ordered_json;

/// The value, or null when it is not finite.
OrderedJson jsonNumber(double value);

/// An array of jsonNumber() entries.
OrderedJson jsonVector(const Eigen::VectorXd& values);

/// An array of rows, each an array of jsonNumber() entries.
OrderedJson jsonMatrix(const Eigen::MatrixXd& matrix);

}  // namespace redlab::cli
