#pragma once
/// \file
/// The matrices of one velocity-level step in the book's layout, as one labelled list that
/// every front end renders: `redundancy-cli rates --verbose` prints its Method and Factor
/// entries, the matrix inspector shows all but the factors and copies them as text or LaTeX.
///
/// In order: the posture q; J_e (Eq. 2.2) and the stacked additional tasks J_c (Eq. 2.33,
/// 2.56); the weights the method reads, diag(W_e), diag(W_c), diag(W_v) (Eq. 2.55-2.59); the
/// method's own matrices: U, Sigma, V and J_e^+ of the SVD (Eq. 2.16-2.17, 2.27), J_e^+ =
/// J_e^T (J_e J_e^T)^-1 (Eq. 2.18), the damped inverse (Eq. 2.47, 2.96), J_a and J_a^-1
/// (Eq. 2.35-2.36), the matrix of Eq. 2.59 and its inverse; the null-space projector
/// I - J_e^+ J_e (Eq. 2.20); x-dot, z-dot_d and v; for the null-space method q-dot's two
/// parts J^+ x-dot (Eq. 2.15) and (I - J^+ J) v (Eq. 2.19-2.21); q-dot. Beyond the chapter:
/// J^+, P, J_c P and (J_c P)_lambda (priority), J_lambda, P and (J_c)_lambda (srpriority), W,
/// dH/dq and the weighted inverse (wln), sigma_i, gamma_i and, given x-dot, the damping of each
/// singular direction (sdls), the box, W with its saturated joints, (J W)^+ and s (sns).

#include <string>
#include <vector>

#include <Eigen/Core>

#include "redlab/methods/tasks/task_block.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/text/labelled_matrix.h"

namespace redlab {

/// What a step was given besides J_e and the tasks; an empty vector is left out of the list.
struct StepInputs {
  Eigen::VectorXd posture{};    ///< q
  Eigen::VectorXd taskRate{};   ///< x-dot
  Eigen::VectorXd secondary{};  ///< v of the null-space method
};

/// The matrices of a step resolved with `settings` (keepMatrices on) into `resolution`, at
/// the end-effector Jacobian `jacobian` with the additional tasks `extra` (zero rows for
/// none). Matrices the method did not produce are listed with an empty value, and a note
/// where the reason is known; the weights are those the method applied, defaults included.
std::vector<LabelledMatrix> methodMatrices(const ResolverSettings& settings,
                                           const Resolution& resolution,
                                           const Eigen::MatrixXd& jacobian, const TaskBlock& extra,
                                           const StepInputs& inputs = {});

/// The matrix an entry stands for: the square matrix of a Diagonal entry, else `value`.
Eigen::MatrixXd fullMatrix(const LabelledMatrix& matrix);

/// The entry with `key`, or nullptr.
const LabelledMatrix* matrixByKey(const std::vector<LabelledMatrix>& matrices,
                                  const std::string& key);
LabelledMatrix* matrixByKey(std::vector<LabelledMatrix>& matrices, const std::string& key);

}  // namespace redlab
