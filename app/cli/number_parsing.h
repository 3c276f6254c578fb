#pragma once
/// \file
/// Reads one number the way the book writes angles: 0.25, -1e-3, pi, pi/12, -pi/2, 2*pi/3, and
/// whole numbers (counts such as --steps) by the rule scenario files follow.

#include <optional>
#include <string>
#include <string_view>

#include "redlab/text/message_text.h"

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

// kLargestInputMagnitude (redlab/message_text.h) is the scenario format's limit, applied to
// every numeric flag: a flag accepts what a file accepts and no more, so a huge but finite
// value is refused as bad input rather than surfacing as a method failure.

/// A count such as N, read by the rule a scenario file's whole-number fields follow: a decimal
/// number whose value is a whole number. "1000", "+1000", "1e3" and "1000.0" are 1000, "010" is
/// ten (never octal); "0x10", "10.5", "pi" and "1e999" are refused. The value is returned as a
/// double (exact up to 2^53); the caller checks its range.
NumberParse parseWholeNumber(std::string_view text);

/// parseWholeNumber() for the value of `flag`, which must lie in lower..upper. Throws
/// InputError naming the flag and quoting the text as typed (an empty text as "an empty
/// value"), e.g. "--steps: must be a whole number from 1 to 10000000, got '0x10'".
long long parseWholeNumberFlag(const std::string& flag, const std::string& text, long long lower,
                               long long upper);

}  // namespace redlab::cli
