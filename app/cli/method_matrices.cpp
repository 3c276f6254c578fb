#include "cli/method_matrices.h"

namespace redlab::cli {

std::vector<LabelledMatrix> verboseMatrices(const RatesRequest& request,
                                            const RatesOutcome& outcome) {
  std::vector<LabelledMatrix> shown;
  for (LabelledMatrix& matrix :
       methodMatrices(request.settings, outcome.resolution, outcome.jacobian, request.extra,
                      StepInputs{request.q, request.taskRate, request.secondary})) {
    const bool derivation = matrix.role == MatrixRole::Method || matrix.role == MatrixRole::Factor;
    if (derivation && matrix.value.size() > 0)
      shown.push_back(std::move(matrix));
  }
  return shown;
}

}  // namespace redlab::cli
