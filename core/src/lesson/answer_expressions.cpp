#include "lesson/answer_expressions.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <muParser.h>

#include "redlab/math_constants.h"

namespace redlab::lesson_detail {
namespace {

std::string trimmed(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos)
    return {};
  const auto last = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(first, last - first + 1));
}

std::string place(int row, int column) {
  return "row " + std::to_string(row) + ", column " + std::to_string(column);
}

}  // namespace

ExpressionGrid splitExpressionGrid(std::string_view text) {
  ExpressionGrid grid;
  std::vector<std::string> row;
  std::string entry;
  int depth = 0;
  const auto endEntry = [&] {
    row.push_back(trimmed(entry));
    entry.clear();
  };
  for (const char c : text) {
    if (c == '(') {
      ++depth;
    } else if (c == ')') {
      // A stray ')' is left for muparser to report in its entry.
      depth = std::max(0, depth - 1);
    } else if (c == ';') {
      endEntry();
      grid.rows.push_back(std::move(row));
      row.clear();
      depth = 0;
      continue;
    } else if (c == ',' && depth == 0) {
      endEntry();
      continue;
    }
    entry.push_back(c);
  }
  endEntry();
  grid.rows.push_back(std::move(row));
  for (std::size_t r = 0; r < grid.rows.size(); ++r)
    for (std::size_t c = 0; c < grid.rows[r].size(); ++c)
      if (grid.rows[r][c].empty()) {
        grid.problem = place(static_cast<int>(r) + 1, static_cast<int>(c) + 1) + " is empty";
        return grid;
      }
  return grid;
}

struct ExpressionEvaluator::Parsers {
  std::vector<std::unique_ptr<mu::Parser>> entries;
};

ExpressionEvaluator::ExpressionEvaluator(int joints)
    : q_(static_cast<std::size_t>(joints), 0.0),
      l_(static_cast<std::size_t>(joints), 0.0),
      parsers_(std::make_unique<Parsers>()) {}

ExpressionEvaluator::~ExpressionEvaluator() = default;

std::string ExpressionEvaluator::add(const std::string& text, int row, int column) {
  auto parser = std::make_unique<mu::Parser>();
  try {
    // muparser's own constants (_pi, _e) are cleared: the answer speaks the book's names only.
    parser->ClearConst();
    parser->DefineConst("pi", kPi);
    for (std::size_t i = 0; i < q_.size(); ++i) {
      parser->DefineVar("q" + std::to_string(i + 1), &q_[i]);
      parser->DefineVar("l" + std::to_string(i + 1), &l_[i]);
    }
    parser->SetExpr(text);
    // muparser parses on the first evaluation; do it now, so that a syntax error is reported
    // before any posture is tried.
    int results = 0;
    parser->Eval(results);
    if (results != 1)
      return place(row, column) + " '" + text + "' gives " + std::to_string(results) +
             " values, one expected";
  } catch (const mu::Parser::exception_type& error) {
    if (error.GetCode() == mu::ecUNASSIGNABLE_TOKEN)
      return "unknown variable " + error.GetToken() + " in " + place(row, column) + " (use q1..q" +
             std::to_string(q_.size()) + ", l1..l" + std::to_string(l_.size()) + " and pi)";
    return place(row, column) + " '" + text + "': " + error.GetMsg();
  }
  parsers_->entries.push_back(std::move(parser));
  return {};
}

double ExpressionEvaluator::evaluate(std::size_t index, const Eigen::VectorXd& q,
                                     const Eigen::VectorXd& l) {
  for (std::size_t i = 0; i < q_.size(); ++i) {
    q_[i] = q[static_cast<Eigen::Index>(i)];
    l_[i] = l[static_cast<Eigen::Index>(i)];
  }
  try {
    const double value = parsers_->entries.at(index)->Eval();
    return std::isfinite(value) ? value : std::numeric_limits<double>::quiet_NaN();
  } catch (const mu::Parser::exception_type&) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace redlab::lesson_detail
