#pragma once
/// \file
/// `run --csv FILE`: the output file opened after the checks that cost no run.

#include <cstdint>
#include <optional>
#include <ostream>

#include "cli/output_file.h"
#include "cli/run_context.h"
#include "cli/run_options.h"
#include "redlab/scenario/scenario.h"

namespace redlab::cli {

/// The CSV of the scene's run, N + 1 rows, as projectedTrajectoryCsvBytes() estimates it.
std::uintmax_t projectedRunCsvBytes(const Scenario& scenario);

/// Opens --csv (OutputFile::open(); "-" is `standardOutput`), or nothing without the flag.
/// Throws InputError naming --csv when the path is the scenario file being run (it would be
/// overwritten with CSV), when it cannot be written, or when the projected CSV is larger than
/// the free space of the file system it goes to (both sizes in the message); all before the
/// run starts.
std::optional<OutputFile> openRunCsv(const RunOptions& options, const Scenario& scenario,
                                     const RunContext& context, std::ostream& standardOutput);

}  // namespace redlab::cli
