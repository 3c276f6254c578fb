#include "cli/matrix_format.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace redlab::cli {
namespace {

std::string formatNonFinite(double value) {
  if (std::isinf(value))
    return value > 0.0 ? "inf" : "-inf";
  return "undefined";
}

std::string padLeft(const std::string& text, std::size_t width) {
  return std::string(width > text.size() ? width - text.size() : 0, ' ') + text;
}

}  // namespace

std::string formatNumber(double value) {
  if (!std::isfinite(value))
    return formatNonFinite(value);
  std::ostringstream text;
  text << value;
  return text.str();
}

std::string formatFixed(double value, int decimals) {
  if (!std::isfinite(value))
    return formatNonFinite(value);
  const double unit = std::pow(10.0, -decimals);
  if (std::abs(value) < 0.5 * unit)
    value = 0.0;
  std::ostringstream text;
  text << std::fixed << std::setprecision(decimals) << value;
  return text.str();
}

std::string formatList(const Eigen::VectorXd& values) {
  std::string text;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    if (i > 0)
      text += ", ";
    text += formatFixed(values[i]);
  }
  return text;
}

void writeMatrix(std::ostream& out, const std::string& name, const Eigen::MatrixXd& matrix) {
  std::vector<std::string> cells;
  std::size_t width = 0;
  for (Eigen::Index i = 0; i < matrix.rows(); ++i)
    for (Eigen::Index j = 0; j < matrix.cols(); ++j) {
      cells.push_back(formatFixed(matrix(i, j)));
      width = std::max(width, cells.back().size());
    }
  out << name << " =\n";
  std::size_t cell = 0;
  for (Eigen::Index i = 0; i < matrix.rows(); ++i) {
    out << "  [ ";
    for (Eigen::Index j = 0; j < matrix.cols(); ++j)
      out << (j == 0 ? "" : "  ") << padLeft(cells[cell++], width);
    out << " ]\n";
  }
}

void writeNumberedVector(std::ostream& out, const std::string& prefix, const std::string& suffix,
                         const Eigen::VectorXd& values, const std::vector<std::string>& units) {
  std::vector<std::string> cells;
  std::size_t width = 0;
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    cells.push_back(formatFixed(values[i]));
    width = std::max(width, cells.back().size());
  }
  for (Eigen::Index i = 0; i < values.size(); ++i) {
    const auto index = static_cast<std::size_t>(i);
    out << "  " << prefix << (i + 1) << suffix << " = " << padLeft(cells[index], width);
    if (index < units.size())
      out << ' ' << units[index];
    out << '\n';
  }
}

}  // namespace redlab::cli
