// libFuzzer target for redundancy-cli's argument handling. The input is split at NUL bytes and
// newlines into an argument vector and handed to runCli(), the whole program as a function.
// Whatever the arguments, runCli() must return 0, 2 or 3 (1 means an exception it did not
// expect: a bug), a refusal (2) must be one stderr line of under 300 characters with nothing
// on stdout, and no output may show NaN unless an argument said it. A crash, a hang or undefined
// behaviour (the build adds ASan and UBSan) is a bug too.
//
// Inputs that would only make the run slow or touch the machine are skipped, not judged:
// --csv writes a file wherever it is told, --steps asks for up to 10^7 steps (a minute each),
// and a path under /proc or /sys may block when read (/proc/kmsg).

#include <cctype>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_app.h"
#include "cli/number_parsing.h"

namespace {

// Enough for every run to stay in milliseconds; the scenarios' own N are at most a few thousand.
constexpr double kMostFuzzedSteps = 2000;
constexpr std::size_t kMaxMessageLength = 300;

std::vector<std::string> splitArguments(const std::uint8_t* data, std::size_t size) {
  std::vector<std::string> args;
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\0' || c == '\n') {
      args.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty() || size == 0)
    args.push_back(current);
  return args;
}

bool asksForManySteps(const std::string& value) {
  const redlab::NumberParse steps = redlab::parseWholeNumber(value);
  return steps.value && *steps.value > kMostFuzzedSteps;
}

bool skipped(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--csv", 0) == 0 || arg.find("proc") != std::string::npos ||
        arg.find("sys") != std::string::npos)
      return true;
    if (arg.rfind("--steps=", 0) == 0 && asksForManySteps(arg.substr(8)))
      return true;
    if (arg == "--steps" && i + 1 < args.size() && asksForManySteps(args[i + 1]))
      return true;
  }
  return false;
}

// "nan" as a word of its own, in any case ("determinant" does not count).
bool mentionsNan(const std::string& text) {
  const auto letter = [](char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0; };
  for (std::size_t i = 0; i + 3 <= text.size(); ++i) {
    const bool nan = std::tolower(static_cast<unsigned char>(text[i])) == 'n' &&
                     std::tolower(static_cast<unsigned char>(text[i + 1])) == 'a' &&
                     std::tolower(static_cast<unsigned char>(text[i + 2])) == 'n';
    if (nan && (i == 0 || !letter(text[i - 1])) && (i + 3 == text.size() || !letter(text[i + 3])))
      return true;
  }
  return false;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::vector<std::string> args = splitArguments(data, size);
  if (skipped(args))
    return -1;  // keeps the input out of the corpus
  std::ostringstream out;
  std::ostringstream err;
  const int code = redlab::cli::runCli(args, out, err);
  const std::string output = out.str();
  const std::string errors = err.str();
  if (code != 0 && code != 2 && code != 3)
    std::abort();  // an internal error: runCli met an exception it did not expect
  if (code == 2) {
    const bool oneLine = !errors.empty() && errors.find('\n') == errors.size() - 1;
    if (!oneLine || errors.size() >= kMaxMessageLength || !output.empty())
      std::abort();  // bad input must be refused in one short line, with nothing computed
  }
  // A message may quote what was typed, shortened in the middle, so the word is only a finding
  // when no argument had the letters at all.
  bool typedNan = false;
  for (std::string arg : args) {
    for (char& c : arg)
      c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    typedNan = typedNan || arg.find("nan") != std::string::npos;
  }
  if (!typedNan && (mentionsNan(output) || mentionsNan(errors)))
    std::abort();
  return 0;
}
