#include "cli/rates_command.h"

#include "cli/exit_codes.h"
#include "cli/json_report.h"
#include "cli/rates_outcome.h"
#include "cli/rates_request.h"
#include "cli/text_report.h"

namespace redlab::cli {

int runRatesCommand(const RatesOptions& options, std::ostream& out, std::ostream& err) {
  const RatesRequest request = buildRatesRequest(options);
  const RatesOutcome outcome = solveRates(request);
  if (request.json)
    writeJsonReport(request, outcome, out);
  else
    writeTextReport(request, outcome, out, err);
  return outcome.resolution.ok() ? kExitOk : kExitMethodFailed;
}

}  // namespace redlab::cli
