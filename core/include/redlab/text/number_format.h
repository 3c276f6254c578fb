#pragma once
/// \file
/// Numbers as the book prints them, for every front end: fixed point with the book's 4
/// decimals, and a short form for messages. The CLI's reports, the matrix inspector and the
/// text it copies all format through here, so they agree to the last character.

#include <string>

namespace redlab {

/// The book's precision: every number of its examples has 4 decimals.
inline constexpr int kBookDecimals = 4;

/// Fixed point with `decimals` decimals. A value that rounds to zero prints without a sign
/// (0.0000, not -0.0000, which reads as a sign error in a homework answer). Non-finite values
/// print as "inf", "-inf" or "undefined", never as NaN. Always a decimal point, whatever the
/// C or C++ locale.
std::string formatFixed(double value, int decimals = kBookDecimals);

/// Shortest readable form, up to 6 significant digits ("0.1", "1e-05"), for messages and
/// parameter lists; non-finite values as formatFixed() prints them.
std::string formatNumber(double value);

}  // namespace redlab
