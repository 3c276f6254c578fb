#pragma once
/// \file
/// Matrices and vectors as text, for every front end, each entry with formatFixed() of
/// number_format.h. Two layouts: the book's, for the matrix inspector and its copy buttons
/// (bracketed columns, right-aligned, the name and the equation number on the middle row, and
/// LaTeX bmatrix environments for slides), and the terminal's, for `redundancy-cli rates
/// --verbose` and the run report (the name on a line of its own, one "[ ... ]" line per row,
/// every entry as wide as the widest). Qt-free, so that the formatting is tested without
/// widgets; below the methods, it includes nothing of the core but text/.

#include <ostream>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/text/labelled_matrix.h"
#include "redlab/text/number_format.h"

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

/// Entries separated by ", ", each with formatFixed(): "0.4466, -0.1511".
std::string formatList(const Eigen::VectorXd& values);

/// Writes the terminal layout: "name =" and one bracketed line per row, every entry padded to
/// the widest:
///   J_e =
///     [ 1.0000  -0.6124  -0.4830 ]
///     [ 0.0000   0.6124   0.1294 ]
void writeMatrix(std::ostream& out, const std::string& name, const Eigen::MatrixXd& matrix);

/// Writes one aligned line per entry, "  <prefix><i><suffix> = <value> <unit>" (i from 1),
/// e.g. "  q2-dot =  0.0319 rad/s". `units` has one entry per value; a missing one is left out.
void writeNumberedVector(std::ostream& out, const std::string& prefix, const std::string& suffix,
                         const Eigen::VectorXd& values, const std::vector<std::string>& units);

}  // namespace redlab
