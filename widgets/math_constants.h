#pragma once
// Constants the widgets share: one definition, so that a unity batch sees one name.

#include <limits>

namespace redlab::gui {

inline constexpr double kPi = 3.14159265358979323846;
/// "No value here": QCustomPlot leaves a gap at a NaN sample.
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace redlab::gui
