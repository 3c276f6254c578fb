#pragma once
/// \file
/// The `rates` command line as typed, before any checking. Lists stay text here so that
/// buildRatesRequest() can report every problem with the flag's name in one place.

#include <optional>
#include <string>

namespace redlab::cli {

struct RatesOptions {
  std::string arm{"PRR"};
  std::string task{"position"};
  std::string method{"dls"};
  // Absent flags stay empty: "not given" differs from "given as an empty list".
  std::optional<std::string> q{};       ///< Joint positions, n entries.
  std::optional<std::string> xdot{};    ///< Desired task rate x-dot^d, m entries.
  std::optional<std::string> lambda{};  ///< Damping factor (dls, nullspace, priority, srpriority).
  std::optional<std::string> gammaMax{};  ///< sdls: bound on max |q-dot_j|.
  std::optional<std::string> qdotMax{};   ///< sns: joint-rate bounds, n entries > 0.
  std::optional<std::string> we{};        ///< diag(W_e), m entries (config).
  std::optional<std::string> wc{};        ///< diag(W_c), one per additional-task row (config).
  std::optional<std::string> wv{};        ///< diag(W_v), n entries (config).
  std::optional<std::string> extra{};     ///< Additional task: orientation or joints.
  std::optional<std::string> zdot{};      ///< Desired rate of the additional task z-dot^d.
  std::optional<std::string> v{};         ///< Secondary vector of the null-space method, n entries.
  bool verbose{false};
  bool json{false};
};

}  // namespace redlab::cli
