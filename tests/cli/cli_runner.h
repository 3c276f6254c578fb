#pragma once
// Runs redundancy-cli in-process through runCli() and keeps what it printed.

#include <cctype>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_app.h"

namespace redlab::cli::testing {

struct CliRun {
  int exitCode{-1};
  std::string out;
  std::string err;
};

inline CliRun runCliArgs(const std::vector<std::string>& args) {
  std::ostringstream out;
  std::ostringstream err;
  CliRun run;
  run.exitCode = runCli(args, out, err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

// The command line split at spaces; the tests need no quoting.
inline CliRun runCliLine(const std::string& line) {
  std::istringstream words(line);
  std::vector<std::string> args;
  for (std::string word; words >> word;)
    args.push_back(word);
  return runCliArgs(args);
}

// "nan" as a word of its own (any case), so words such as "determinant" do not count.
inline bool mentionsNan(const std::string& text) {
  const auto isLetter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  const auto lower = [](char c) {
    return static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  };
  for (std::size_t i = 0; i + 3 <= text.size(); ++i) {
    const bool nan =
        lower(text[i]) == 'n' && lower(text[i + 1]) == 'a' && lower(text[i + 2]) == 'n';
    const bool wordStart = i == 0 || !isLetter(text[i - 1]);
    const bool wordEnd = i + 3 == text.size() || !isLetter(text[i + 3]);
    if (nan && wordStart && wordEnd)
      return true;
  }
  return false;
}

inline int lineCount(const std::string& text) {
  int lines = 0;
  for (char c : text)
    if (c == '\n')
      ++lines;
  return lines;
}

}  // namespace redlab::cli::testing
