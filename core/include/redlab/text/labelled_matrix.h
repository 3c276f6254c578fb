#pragma once
/// \file
/// A matrix with the names it is shown under: the plain data that the methods fill
/// (methods/method_matrices.h lists one step's) and the text layer writes (matrix_text.h). It
/// sits in text/, below the methods, so that formatting a matrix needs nothing of the solvers.

#include <string>

#include <Eigen/Core>

namespace redlab {

/// How an entry's `value` stands for the matrix it names.
enum class MatrixShape {
  Matrix,  ///< `value` is the matrix.
  Vector,  ///< `value` is a column vector.
  /// `value` holds the diagonal of a diagonal matrix as a column; front ends show it as the
  /// list diag(name) or expand it with fullMatrix() (methods/method_matrices.h).
  Diagonal,
};

/// What an entry is to the step, so that each front end picks what it shows.
enum class MatrixRole {
  Given,   ///< What the step was given: q, x-dot, z-dot_d, v.
  Method,  ///< J_e, J_c, the weights and the matrices the method forms from them.
  Factor,  ///< Factors of a method matrix: U, Sigma, V of the SVD behind J_e^+ (Eq. 2.27).
  /// A matrix the method does not form that explains what it does: I - J_e^+ J_e beside the
  /// methods other than the null-space one (with the exact J_e^+ when they have none).
  Insight,
  Rate,  ///< q-dot and, for the null-space method, its particular and homogeneous parts.
};

/// A matrix with the names it is shown under.
struct LabelledMatrix {
  /// Plain-text name in UTF-8, as the book writes it ("J_e⁺"), but q-dot as the app writes
  /// joint rates, "dq/dt": q with a combining dot above (U+0307) is missing from many fonts.
  std::string name{};
  std::string latexName{};  ///< The same in LaTeX math: "J_e^{+}".
  std::string equation{};   ///< The book's equation number(s), "2.16"; may be empty.
  std::string note{};       ///< A short remark shown after the equation, "damped"; may be empty.
  Eigen::MatrixXd value{};  ///< Empty when the method did not produce it (e.g. a singular J_a).
  /// The name in ASCII for a terminal, "J_e^+ = v sigma* u^T"; with the equation in it where
  /// the book's form says more than the symbol.
  std::string asciiName{};
  std::string key{};  ///< snake_case identifier, unique in a list: "pseudo_inverse".
  MatrixShape shape{MatrixShape::Matrix};
  MatrixRole role{MatrixRole::Method};
};

}  // namespace redlab
