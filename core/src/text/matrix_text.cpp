#include "redlab/text/matrix_text.h"

#include <algorithm>

#include "redlab/text/number_format.h"

namespace redlab {
namespace {

// Bracket pieces: the book's tall brackets need a top, middle and bottom piece.
constexpr const char* kLeftTop = "\u23A1";
constexpr const char* kLeftMiddle = "\u23A2";
constexpr const char* kLeftBottom = "\u23A3";
constexpr const char* kRightTop = "\u23A4";
constexpr const char* kRightMiddle = "\u23A5";
constexpr const char* kRightBottom = "\u23A6";

// Display width of a UTF-8 string: one column per code point, except the combining marks
// U+0300-U+036F (the dot of q-dot is one), which sit on the previous character.
int displayWidth(const std::string& text) {
  int width = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if ((c & 0xC0) == 0x80)
      continue;  // a continuation byte
    const auto next = i + 1 < text.size() ? static_cast<unsigned char>(text[i + 1]) : 0;
    const bool combining = c == 0xCC || (c == 0xCD && next <= 0xAF);
    if (!combining)
      ++width;
  }
  return width;
}

std::string padLeft(const std::string& text, int width) {
  const int missing = width - displayWidth(text);
  return missing > 0 ? std::string(missing, ' ') + text : text;
}

std::string equationSuffix(const LabelledMatrix& matrix) {
  std::string suffix;
  if (!matrix.equation.empty())
    suffix += "(" + equationReference(matrix.equation) + ")";
  if (!matrix.note.empty())
    suffix += (suffix.empty() ? "" : " ") + matrix.note;
  return suffix;
}

}  // namespace

std::string equationReference(const std::string& equation) {
  if (equation.empty())
    return {};
  // The book's equations are numbers (2.14, 2.59); a paper is cited by name and year.
  const bool number = equation[0] >= '0' && equation[0] <= '9';
  return number ? "Eq. " + equation : equation;
}

std::string formatEntry(double value) {
  return formatFixed(value, kBookDecimals);
}

std::string shownName(const LabelledMatrix& matrix) {
  return matrix.shape == MatrixShape::Diagonal ? "diag(" + matrix.name + ")" : matrix.name;
}

std::string shownLatexName(const LabelledMatrix& matrix) {
  return matrix.shape == MatrixShape::Diagonal ? "\\operatorname{diag}(" + matrix.latexName + ")"
                                               : matrix.latexName;
}

Eigen::MatrixXd shownValue(const LabelledMatrix& matrix) {
  if (matrix.shape == MatrixShape::Diagonal)
    return Eigen::Map<const Eigen::RowVectorXd>(matrix.value.data(), matrix.value.size());
  return matrix.value;
}

namespace {

// The entries of a matrix as text, row by row, and the width of each column: the one place
// both layouts get their numbers from.
struct EntryCells {
  std::vector<std::vector<std::string>> rows{};
  std::vector<int> columnWidths{};

  int widest() const {
    return columnWidths.empty() ? 0 : *std::max_element(columnWidths.begin(), columnWidths.end());
  }
};

EntryCells entryCells(const Eigen::MatrixXd& a) {
  EntryCells cells;
  cells.columnWidths.assign(static_cast<std::size_t>(a.cols()), 0);
  for (Eigen::Index i = 0; i < a.rows(); ++i) {
    std::vector<std::string>& row = cells.rows.emplace_back();
    for (Eigen::Index j = 0; j < a.cols(); ++j) {
      row.push_back(formatEntry(a(i, j)));
      int& width = cells.columnWidths[static_cast<std::size_t>(j)];
      width = std::max(width, displayWidth(row.back()));
    }
  }
  return cells;
}

// The book's bracketed rows of a non-empty matrix: entries right-aligned per column.
std::vector<std::string> bracketLines(const Eigen::MatrixXd& a) {
  const EntryCells cells = entryCells(a);
  const std::size_t rows = cells.rows.size();
  std::vector<std::string> lines;
  for (std::size_t i = 0; i < rows; ++i) {
    const bool top = i == 0;
    const bool bottom = i + 1 == rows;
    std::string line = rows == 1 ? "[" : top ? kLeftTop : bottom ? kLeftBottom : kLeftMiddle;
    for (std::size_t j = 0; j < cells.rows[i].size(); ++j)
      line += "  " + padLeft(cells.rows[i][j], cells.columnWidths[j]);
    line += "  ";
    line += rows == 1 ? "]" : top ? kRightTop : bottom ? kRightBottom : kRightMiddle;
    lines.push_back(line);
  }
  return lines;
}

}  // namespace

std::string formatMatrixBody(const Eigen::MatrixXd& value) {
  if (value.size() == 0)
    return "(empty)";
  std::string text;
  for (const std::string& line : bracketLines(value))
    text += (text.empty() ? "" : "\n") + line;
  return text;
}

std::string formatMatrixText(const LabelledMatrix& matrix) {
  const std::string lead = shownName(matrix) + " = ";
  const std::string suffix = equationSuffix(matrix);
  if (matrix.value.size() == 0)
    return lead + "(empty)" + (suffix.empty() ? "" : "   " + suffix);

  const std::vector<std::string> lines = bracketLines(shownValue(matrix));
  // The name and the equation number sit on the middle row, as the book sets them.
  const std::size_t middle = (lines.size() - 1) / 2;
  const std::string blank(displayWidth(lead), ' ');
  std::string text;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    text += (i == middle ? lead : blank) + lines[i];
    if (i == middle && !suffix.empty())
      text += "   " + suffix;
    if (i + 1 < lines.size())
      text += '\n';
  }
  return text;
}

std::string formatMatrixLatex(const LabelledMatrix& matrix) {
  const Eigen::MatrixXd a = shownValue(matrix);
  std::string text = "% " + shownName(matrix);
  if (!matrix.note.empty())
    text += " (" + matrix.note + ")";
  text += "\n\\[\n" + shownLatexName(matrix) + " = ";
  if (a.size() == 0) {
    text += "\\text{(empty)}";
  } else {
    text += "\\begin{bmatrix}\n";
    for (Eigen::Index i = 0; i < a.rows(); ++i) {
      text += " ";
      for (Eigen::Index j = 0; j < a.cols(); ++j)
        text += (j > 0 ? " & " : "") + formatEntry(a(i, j));
      text += i + 1 < a.rows() ? " \\\\\n" : "\n";
    }
    text += "\\end{bmatrix}";
  }
  if (!matrix.equation.empty())
    text += " \\tag{" + matrix.equation + "}";
  text += "\n\\]";
  return text;
}

namespace {

template <typename Format>
std::string joinBlocks(const std::vector<LabelledMatrix>& matrices, Format format) {
  std::string text;
  for (std::size_t k = 0; k < matrices.size(); ++k) {
    if (k > 0)
      text += "\n\n";
    text += format(matrices[k]);
  }
  return matrices.empty() ? text : text + "\n";
}

}  // namespace

std::string formatMatricesText(const std::vector<LabelledMatrix>& matrices) {
  return joinBlocks(matrices, formatMatrixText);
}

std::string formatMatricesLatex(const std::vector<LabelledMatrix>& matrices) {
  return joinBlocks(matrices, formatMatrixLatex);
}

std::string formatList(const Eigen::VectorXd& values) {
  std::string text;
  for (Eigen::Index i = 0; i < values.size(); ++i)
    text += (i > 0 ? ", " : "") + formatEntry(values[i]);
  return text;
}

void writeMatrix(std::ostream& out, const std::string& name, const Eigen::MatrixXd& matrix) {
  const EntryCells cells = entryCells(matrix);
  const int width = cells.widest();
  out << name << " =\n";
  for (const std::vector<std::string>& row : cells.rows) {
    out << "  [ ";
    for (std::size_t j = 0; j < row.size(); ++j)
      out << (j == 0 ? "" : "  ") << padLeft(row[j], width);
    out << " ]\n";
  }
}

void writeNumberedVector(std::ostream& out, const std::string& prefix, const std::string& suffix,
                         const Eigen::VectorXd& values, const std::vector<std::string>& units) {
  // A column vector: one cell per row, all padded to the widest.
  const EntryCells cells = entryCells(values);
  const int width = cells.widest();
  for (std::size_t i = 0; i < cells.rows.size(); ++i) {
    out << "  " << prefix << (i + 1) << suffix << " = " << padLeft(cells.rows[i][0], width);
    if (i < units.size())
      out << ' ' << units[i];
    out << '\n';
  }
}

}  // namespace redlab
