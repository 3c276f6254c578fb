#include "cli/run_csv_output.h"

#include <string>

#include "cli/input_error.h"
#include "cli/run_progress.h"
#include "redlab/motion/trajectory_csv.h"

namespace redlab::cli {
namespace {

// "212 kB (212266 bytes)": the rounded size to read and the exact one to compare with df.
std::string sizeText(std::uintmax_t bytes) {
  const std::string rounded = formatByteSize(bytes);
  return bytes < 1000 ? rounded : rounded + " (" + std::to_string(bytes) + " bytes)";
}

}  // namespace

std::uintmax_t projectedRunCsvBytes(const Scenario& scenario) {
  return projectedTrajectoryCsvBytes(scenario.problem,
                                     static_cast<long long>(scenario.plan.intervals) + 1);
}

std::optional<OutputFile> openRunCsv(const RunOptions& options, const Scenario& scenario,
                                     const RunContext& context, std::ostream& standardOutput) {
  if (!options.csv)
    return std::nullopt;
  const std::string& path = *options.csv;
  // The scenario was read before, but the user would lose the file.
  if (isSameFile(path, scenario.source))
    throw InputError(
        "--csv", "'" + path + "' is the scenario file being run" +
                     (path == scenario.source ? std::string()
                                              : " (the same file as '" + scenario.source + "')") +
                     "; writing the CSV there would overwrite it");
  OutputFile file = OutputFile::open("--csv", path, standardOutput);
  if (file.replacesFile() && context.freeBytes) {
    const std::uintmax_t needed = projectedRunCsvBytes(scenario);
    const std::optional<std::uintmax_t> free = context.freeBytes(file.directory());
    // The temporary file needs the whole size: the old file's space is freed by the rename.
    if (free && needed > *free)
      throw InputError("--csv", "the CSV would take about " + sizeText(needed) +
                                    ", N + 1 = " + std::to_string(scenario.plan.intervals + 1) +
                                    " rows, but the file system of '" + file.directory() +
                                    "' has " + sizeText(*free) + " free");
  }
  return file;
}

}  // namespace redlab::cli
