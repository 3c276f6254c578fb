#pragma once
/// \file
/// The `run` command line as typed.

#include <optional>
#include <string>

namespace redlab::cli {

struct RunOptions {
  std::string scenario{};                   ///< A name (example-2.6) or a path.
  bool json{false};                         ///< One JSON object instead of the text summary.
  std::optional<std::string> csv{};         ///< Where to write one row per recorded step.
  std::optional<std::string> integrator{};  ///< euler or rk4, replacing the file's.
  std::optional<int> steps{};               ///< N, replacing the file's intervals.
};

}  // namespace redlab::cli
