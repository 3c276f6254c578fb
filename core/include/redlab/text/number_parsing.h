#pragma once
/// \file
/// Numbers as users type them, in every front end: the command line's flags and the app's
/// fields read one number the way the book writes angles (0.25, -1e-3, pi, pi/12, -pi/2,
/// 2*pi/3) and lists of them ("0.25, pi/12, pi/3"), refuse everything else with one set of
/// messages, and read counts (--steps, N) by the rule scenario files follow. Locale-independent:
/// the decimal point is '.', whatever the C or C++ locale says.

#include <optional>
#include <string>
#include <string_view>

#include <Eigen/Core>

namespace redlab {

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

/// A count such as N, read by the rule a scenario file's whole-number fields follow: a decimal
/// number whose value is a whole number. "1000", "+1000", "1e3" and "1000.0" are 1000, "010" is
/// ten (never octal); "0x10", "10.5", "pi" and "1e999" are refused. The value is returned as a
/// double (exact up to 2^53); the caller checks its range.
NumberParse parseWholeNumber(std::string_view text);

/// One number typed by a user, or the message that says what is wrong with it.
struct NumberReading {
  std::optional<double> value{};
  /// Empty when value is set; else a whole clause that quotes the text, "'abc' is not a
  /// number (write e.g. 0.25, -1e-3, pi/12 or 2*pi/3)", or "the value is empty".
  std::string problem{};
};

/// parseNumberExpression() of `text`, also refusing a magnitude above kLargestInputMagnitude
/// (message_text.h), the limit of every number in a scenario file: a field or a flag accepts
/// what a file accepts and no more.
NumberReading readNumber(std::string_view text);

/// parseWholeNumber() of `text` with the same magnitude limit and messages as readNumber().
NumberReading readWholeNumber(std::string_view text);

/// A comma-separated list of numbers typed by a user, or the message that says what is wrong.
struct NumberListReading {
  Eigen::VectorXd values{};  ///< One entry per item; empty when there is a problem.
  /// Empty when the list was read; else a clause naming the item, "item 2 'x' is not a number
  /// (...)", or "the list is empty (give comma-separated numbers, e.g. 0.5,0)".
  std::string problem{};

  /// Whether the list was read.
  bool ok() const { return problem.empty(); }
};

/// Reads "a, b, c": each item by readNumber()'s grammar and limit; an empty list, an empty
/// item and a list of more than 1000 items (far beyond any arm's joints) are refused.
NumberListReading readNumberList(std::string_view text);

}  // namespace redlab
