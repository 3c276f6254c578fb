#include "cli/scenario_argument.h"

#include <filesystem>
#include <string>
#include <system_error>

#include "cli/input_error.h"
#include "redlab/text/message_text.h"

namespace redlab::cli {

namespace fs = std::filesystem;

std::optional<std::string> notARegularFile(const std::string& path) {
  if (path.empty())
    return std::nullopt;
  std::error_code error;
  // status() follows symbolic links, so a link to /dev/zero is reported as the device it is.
  const fs::file_status status = fs::status(path, error);
  if (error || !fs::exists(status) || fs::is_regular_file(status))
    return std::nullopt;
  switch (status.type()) {
    case fs::file_type::directory:
      return "is a directory, not a scenario file";
    case fs::file_type::character:
      return "is not a regular file (a character device); give a scenario .json file";
    case fs::file_type::block:
      return "is not a regular file (a block device); give a scenario .json file";
    case fs::file_type::fifo:
      return "is not a regular file (a FIFO); give a scenario .json file";
    case fs::file_type::socket:
      return "is not a regular file (a socket); give a scenario .json file";
    default:
      return "is not a regular file; give a scenario .json file";
  }
}

std::string resolveScenarioPath(const std::string& nameOrPath) {
  try {
    return findScenario(nameOrPath);
  } catch (const ScenarioError&) {
    // Asked only after the search failed, so that a shipped scenario "foo" still wins over a
    // directory "foo" in the working directory.
    if (const std::optional<std::string> problem = notARegularFile(nameOrPath))
      throw ScenarioError(nameOrPath, "", *problem);
    throw;
  }
}

Scenario loadScenarioArgument(const std::string& nameOrPath) {
  // An empty word names no file: say so rather than "no such file" of an empty path.
  if (nameOrPath.empty())
    throw InputError("scenario", "got an empty value; give a name from 'examples' or a .json file");
  // Nor does a word of spaces alone, which the search would print as " : no such scenario".
  if (nameOrPath.find_first_not_of(" \t") == std::string::npos)
    throw InputError("scenario", "got " + quoteTyped(nameOrPath) +
                                     ", only blanks; give a name from 'examples' or a .json file");
  return loadScenarioFile(resolveScenarioPath(nameOrPath));
}

}  // namespace redlab::cli
