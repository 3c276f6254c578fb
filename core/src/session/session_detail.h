#pragma once
// Small helpers the lab session's source files share; internal to the core library.

#include <chrono>
#include <cmath>
#include <cstddef>
#include <string>

#include "redlab/methods/velocity_resolver.h"
#include "redlab/session/lab_defaults.h"

namespace redlab::session_detail {

inline double microsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
      .count();
}

// Room for the samples of a whole trace window at this frame length, so that a steady live
// loop never grows its traces.
inline std::size_t traceCapacity(double timeStep) {
  return static_cast<std::size_t>(std::ceil(kTraceSeconds / timeStep)) + 2;
}

// The live arm counts as stuck when it stands (its tip moves less than kStuckDistance) for
// kStuckSeconds while it is more than kStuckDistance from its target.
inline constexpr double kStuckDistance = 1e-3;  // m
inline constexpr double kStuckSeconds = 1.0;

inline std::string methodTitle(const ResolverSettings& settings) {
  return methodInfo(settings.method).title;
}

}  // namespace redlab::session_detail
