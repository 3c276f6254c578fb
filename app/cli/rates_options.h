#pragma once
/// \file
/// The `rates` command line as typed, before any checking. Lists stay text here so that
/// buildRatesRequest() can report every problem with the flag's name in one place.

#include <map>
#include <optional>
#include <string>

namespace redlab::cli {

struct RatesOptions {
  std::string arm{"PRR"};
  std::string task{"position"};
  std::string method{"dls"};
  // Absent flags stay empty: "not given" differs from "given as an empty list".
  std::optional<std::string> q{};     ///< Joint positions, n entries.
  std::optional<std::string> xdot{};  ///< Desired task rate x-dot^d, m entries.
  /// The values of the method parameters' flags (parameter_flags.h), by their catalogue keys
  /// ("lambda", "we", ...); a flag that was not given has no entry.
  std::map<std::string, std::string> parameters{};
  std::optional<std::string> extra{};  ///< Additional task: orientation or joints.
  std::optional<std::string> zdot{};   ///< Desired rate of the additional task z-dot^d.
  bool verbose{false};
  bool json{false};

  /// The value of the parameter flag `key`, or empty when it was not given.
  std::optional<std::string> parameter(const std::string& key) const {
    const auto found = parameters.find(key);
    return found == parameters.end() ? std::nullopt : std::optional<std::string>(found->second);
  }
};

}  // namespace redlab::cli
