#pragma once
// Constants the core's sources share (one definition, so that unity batches see one name).

namespace redlab::detail {

inline constexpr double kPi = 3.14159265358979323846;

}  // namespace redlab::detail
