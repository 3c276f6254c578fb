#pragma once
// Typed Jacobians: a matrix of expressions in q1..qn and l1..ln, split into rows and entries
// here and evaluated by muparser, which stays behind this header. Used by exercise_check.cpp.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

namespace redlab::lesson_detail {

/// The entries of a typed matrix, row by row, or why it could not be split.
struct ExpressionGrid {
  std::vector<std::vector<std::string>> rows{};
  std::string problem{};  ///< Empty when split: "row 2, column 3 is empty".
};

/// Splits `text` into rows at ';' and each row into entries at the commas outside parentheses,
/// so that a function of two arguments (atan2(q2, q1)) stays one entry.
ExpressionGrid splitExpressionGrid(std::string_view text);

/// The compiled entries of one typed matrix over the variables q1..qn, l1..ln and the constant
/// pi (and nothing else, so that a mistyped name is reported rather than taken as zero).
class ExpressionEvaluator {
 public:
  explicit ExpressionEvaluator(int joints);
  ~ExpressionEvaluator();
  ExpressionEvaluator(const ExpressionEvaluator&) = delete;
  ExpressionEvaluator& operator=(const ExpressionEvaluator&) = delete;

  /// Adds the entry at `row`, `column` (1-based, for the message). Returns why it cannot be
  /// evaluated ("unknown variable q4 in row 1, column 2", "row 2, column 1 'sin(q1': ..."), or
  /// an empty string when it was added.
  std::string add(const std::string& text, int row, int column);

  /// The value of entry `index` (in the order added) at the posture `q` and link lengths `l`
  /// (n entries each); NaN where the expression is undefined there (a division by zero).
  double evaluate(std::size_t index, const Eigen::VectorXd& q, const Eigen::VectorXd& l);

 private:
  struct Parsers;
  std::vector<double> q_;
  std::vector<double> l_;
  std::unique_ptr<Parsers> parsers_;
};

}  // namespace redlab::lesson_detail
