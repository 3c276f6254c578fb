#pragma once
/// \file
/// The words for the integrators of step 5 (Sec. 2.3, Eq. 2.71): "euler" and "rk4", as the
/// scenario format writes them and `redundancy-cli run --integrator` takes them.

#include <optional>
#include <string>
#include <vector>

#include "redlab/motion/trajectory.h"

namespace redlab {

/// An integrator and its word.
struct IntegratorName {
  Integrator integrator;
  const char* key;
};

/// Every integrator, the book's Euler first.
const std::vector<IntegratorName>& integratorCatalogue();
/// The word of `integrator`.
const char* integratorKey(Integrator integrator);
/// The integrator a word names (case-sensitive); empty when unknown.
std::optional<Integrator> integratorFromKey(const std::string& key);

}  // namespace redlab
