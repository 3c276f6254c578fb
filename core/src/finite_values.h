#pragma once
// A finiteness test for the small vectors and matrices every step checks; internal to the core.

#include <cstdint>
#include <cstring>

#include <Eigen/Core>

namespace redlab::detail {

/// True when none of the `count` doubles at `values` is NaN or infinite. It looks at the
/// exponent bits (all ones for NaN and infinity), so the loop has no branch and no floating
/// point dependency chain. A run checks postures, Jacobians and task blocks of a handful of
/// entries several times per step, too few for Eigen's allFinite() or a reduction to pay for
/// their set-up.
inline bool allFiniteValues(const double* values, Eigen::Index count) {
  constexpr std::uint64_t kExponentBits = 0x7ff0000000000000ULL;
  std::uint64_t nonFinite = 0;
  if (count <= 4) {
    // A posture or task rate of the book's arms: x * 0 is NaN exactly for NaN and infinity
    // and +-0 otherwise, so two instructions per entry, where the vector loop below would
    // spend more on its set-up than on the entries.
    double probe = 0.0;
    for (Eigen::Index i = 0; i < count; ++i)
      probe += values[i] * 0.0;
    return probe == 0.0;
  }
  for (Eigen::Index i = 0; i < count; ++i) {
    std::uint64_t bits;
    std::memcpy(&bits, values + i, sizeof bits);
    nonFinite |= static_cast<std::uint64_t>((bits & kExponentBits) == kExponentBits);
  }
  return nonFinite == 0;
}

template <typename Derived>
bool allFiniteValues(const Eigen::PlainObjectBase<Derived>& values) {
  return allFiniteValues(values.data(), values.size());
}

}  // namespace redlab::detail
