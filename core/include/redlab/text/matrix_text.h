#pragma once
/// \file
/// The core's labelled matrices (method_matrices.h) written the way the book prints them, for
/// the matrix inspector and its copy buttons: plain text with bracketed columns (4 decimals,
/// right-aligned, the name and the equation number on the middle row) and LaTeX bmatrix
/// environments for slides. Qt-free, so that the formatting is tested without widgets.

#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/methods/method_matrices.h"

namespace redlab {

/// One entry with the book's kBookDecimals decimals: formatFixed() of the core, so that the
/// inspector prints every number exactly as `redundancy-cli` does (a negative zero as
/// 0.0000, the non-finite values as "inf", "-inf" and "undefined").
std::string formatEntry(double value);

/// The name an entry is shown under: diag(W_e) for a diagonal matrix given by its entries.
std::string shownName(const LabelledMatrix& matrix);
/// The same in LaTeX: \operatorname{diag}(W_e) for a diagonal matrix.
std::string shownLatexName(const LabelledMatrix& matrix);
/// The numbers an entry shows: the entries of a diagonal matrix as one row, else its value.
Eigen::MatrixXd shownValue(const LabelledMatrix& matrix);

/// Where an entry comes from, as shown beside its name: "Eq. 2.14" for one of the book's
/// equations, the paper itself ("Flacco 2015") for the methods beyond chapter 2; empty for none.
std::string equationReference(const std::string& equation);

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

}  // namespace redlab
