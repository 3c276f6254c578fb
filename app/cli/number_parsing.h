#pragma once
/// \file
/// Reads one number the way the book writes angles: 0.25, -1e-3, pi, pi/12, -pi/2, 2*pi/3.

#include <optional>
#include <string>
#include <string_view>

namespace redlab::cli {

/// The value of a number expression, or why there is none.
struct NumberParse {
  std::optional<double> value{};
  std::string problem{};  ///< Empty when value is set; else completes "'text' ...".
  /// False when echoing the text would only repeat a word such as "nan" back to the user.
  bool quoteText{true};
};

/// Grammar: [+|-] factor {(*|/) factor}, factor = decimal | pi, with optional whitespace around
/// the whole text only. Deliberately small and strict: no parentheses, no implicit products
/// ("2pi"), and NaN, infinity or results that overflow are rejected, because every value is a
/// joint position, a rate or a weight that must be a finite number.
NumberParse parseNumberExpression(std::string_view text);

}  // namespace redlab::cli
