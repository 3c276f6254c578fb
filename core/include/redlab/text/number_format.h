#pragma once
/// \file
/// Numbers as the book prints them, for every front end: fixed point with the book's 4
/// decimals, a short form for messages and the shortest exact form. The CLI's reports, the matrix
/// inspector and the text it copies all format through here, so they agree to the last character.

#include <string>

namespace redlab {

/// The book's precision: every number of its examples has 4 decimals.
inline constexpr int kBookDecimals = 4;

/// From this magnitude on formatFixed() writes scientific notation with the same number of
/// decimals (1.2346e+07): no quantity of a planar exercise comes near it, and fixed point would
/// print all 301 digits of 1e300 in a report of a run that blew up.
inline constexpr double kLargestFixedMagnitude = 1e6;

/// The one rule of the text reports. Fixed point with `decimals` decimals below
/// kLargestFixedMagnitude, scientific from there on. A value that rounds to zero prints without
/// a sign (0.0000, not -0.0000, which reads as a sign error in a homework answer). Non-finite
/// values print as "undefined" (where JSON writes null), never as inf or NaN. Always a decimal
/// point, whatever the C or C++ locale.
std::string formatFixed(double value, int decimals = kBookDecimals);

/// Shortest readable form, up to 6 significant digits ("0.1", "1e-05", "1e+300"), for messages
/// and parameter lists; non-finite values as formatFixed() prints them.
std::string formatNumber(double value);

/// The fewest significant digits (at most 17) that read back as the same double, as printf's
/// "%g" writes them in the C locale ("0.1", "2.5", "1e+300"), so that a message quotes a
/// number as it was given: always a decimal point, whatever the C or C++ locale. Non-finite
/// values as formatFixed() prints them.
std::string formatShortest(double value);

}  // namespace redlab
