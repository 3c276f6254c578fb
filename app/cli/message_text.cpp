#include "cli/message_text.h"

#include <algorithm>
#include <cstdio>

#include "redlab/scenario/scenario.h"

namespace redlab::cli {
namespace {

// How much of one typed value or one part of a scenario diagnostic a message shows. Together
// with the fixed words around them they stay under kMaxMessageLength.
constexpr std::size_t kLongestQuoted = 40;
constexpr std::size_t kLongestSource = 70;
constexpr std::size_t kLongestField = 60;
// The problem gets what the source and the field leave of the line, after "redundancy-cli: ",
// but never less than this.
constexpr std::size_t kShortestProblem = 100;
constexpr std::size_t kProgramPrefix = 16;

std::string escapedControls(std::string_view text, bool breaksAsSpaces) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const unsigned char byte = static_cast<unsigned char>(c);
    if (breaksAsSpaces && (c == '\n' || c == '\r')) {
      out += ' ';
    } else if (byte < 0x20 || byte == 0x7f) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\x%02x", byte);
      out += escaped;
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string quoteTyped(std::string_view text) {
  if (text.empty())
    return "an empty value";
  return "'" + elideMiddle(escapedControls(text, false), kLongestQuoted) + "'";
}

std::string singleLine(std::string_view text) {
  return escapedControls(text, true);
}

std::string compactScenarioMessage(const ScenarioError& error) {
  std::string message = elideMiddle(singleLine(error.source()), kLongestSource);
  if (error.line() > 0)
    message += ":" + std::to_string(error.line()) + ":" + std::to_string(error.column());
  if (!error.field().empty())
    message += ": " + elideMiddle(singleLine(error.field()), kLongestField);
  message += ": ";
  // Under kMaxMessageLength with the newline: at most kMaxMessageLength - 1 characters in all.
  const std::size_t used = kProgramPrefix + message.size() + 2;
  const std::size_t room = used < kMaxMessageLength ? kMaxMessageLength - used : 0;
  return message + elideMiddle(singleLine(error.problem()), std::max(room, kShortestProblem));
}

}  // namespace redlab::cli
