#include "cli/matrix_format.h"

#include <algorithm>

namespace redlab::cli {
namespace {

std::string padLeft(const std::string& text, std::size_t width) {
  return std::string(width > text.size() ? width - text.size() : 0, ' ') + text;
}

}  // namespace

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
