#pragma once
/// \file
/// Helpers that keep diagnostics short and helpful, shared by the scenario reader, the number
/// parser (number_parsing.h) and the CLI:
/// a 5000-digit number or a 4000-character path must not turn a message into a screenful, and
/// a misspelt key or command should get a "did you mean".

#include <cstddef>
#include <string>
#include <string_view>

namespace redlab {

/// The largest magnitude any number may have, in a scenario file or on the command line: far
/// beyond every physical quantity of the app, and small enough that squares and products of
/// two such numbers stay finite (lambda^2, weights times Jacobian entries).
inline constexpr double kLargestInputMagnitude = 1e12;

/// `text` unchanged if it has at most `longest` bytes, else its start and end around "..."
/// (the middle is dropped, since both ends tend to matter: a path's file name, a number's
/// exponent). Cuts only between UTF-8 characters.
std::string elideMiddle(std::string_view text, std::size_t longest);

/// What the user typed, quoted for a message: control characters escaped (\n, \x1b) and bytes
/// that are not UTF-8 replaced (printable_text.h), at most about 40 characters shown. "'abc'";
/// an empty text reads "an empty value".
std::string quoteTyped(std::string_view text);

/// Line breaks replaced by spaces, other control characters escaped and bytes that are not
/// UTF-8 replaced (printable_text.h), so the text is one printable line.
std::string singleLine(std::string_view text);

/// Levenshtein distance, for "did you mean" hints; keys are short, so the quadratic cost is
/// nothing.
std::size_t editDistance(std::string_view a, std::string_view b);

}  // namespace redlab
