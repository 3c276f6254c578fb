#pragma once
/// \file
/// Matrices written the way the book prints them, for the matrix inspector and its copy
/// buttons: plain text with bracketed columns (4 decimals, right-aligned, the name and the
/// equation number on the middle row) and LaTeX bmatrix environments for slides. Qt-free, so
/// that the formatting is tested without widgets.

#include <string>
#include <vector>

#include <Eigen/Core>

namespace redlab::gui {

/// Decimals of every printed entry, as in the book's examples.
inline constexpr int kMatrixDecimals = 4;

/// A matrix with the names it is shown under.
struct LabelledMatrix {
  std::string name{};       ///< Plain-text name, e.g. "J_e+" (UTF-8 allowed).
  std::string latexName{};  ///< The same in LaTeX math, e.g. "J_e^{+}".
  std::string equation{};   ///< The book's equation number(s), e.g. "2.16"; may be empty.
  std::string note{};       ///< A short remark shown after the equation, e.g. "damped".
  Eigen::MatrixXd value{};
};

/// One entry with kMatrixDecimals decimals; a negative zero prints as 0.0000 and the
/// non-finite values as "nan", "inf" and "-inf".
std::string formatEntry(double value);

/// Only the bracketed rows of `value` (no name), lines joined by '\n'; "(empty)" when empty.
std::string formatMatrixBody(const Eigen::MatrixXd& value);

/// The plain-text block of one matrix, lines joined by '\n' and no trailing newline:
///
///          ⎡ 1.0000  -0.9659 ⎤
///   J_e =  ⎣ 0.0000   0.6124 ⎦   (Eq. 2.14)
///
/// One-row matrices use [ ]. An empty matrix prints as "name = (empty)".
std::string formatMatrixText(const LabelledMatrix& matrix);

/// The LaTeX of one matrix: a comment line with the plain name, then
/// \[ name = \begin{bmatrix} ... \end{bmatrix} \tag{eq} \] (amsmath).
std::string formatMatrixLatex(const LabelledMatrix& matrix);

/// All blocks of formatMatrixText(), separated by an empty line, with a trailing newline.
std::string formatMatricesText(const std::vector<LabelledMatrix>& matrices);
/// All blocks of formatMatrixLatex(), separated by an empty line, with a trailing newline.
std::string formatMatricesLatex(const std::vector<LabelledMatrix>& matrices);

}  // namespace redlab::gui
