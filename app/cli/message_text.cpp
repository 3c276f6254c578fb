#include "cli/message_text.h"

#include <algorithm>

#include "redlab/scenario/scenario.h"

namespace redlab::cli {
namespace {

// How much of one part of a scenario diagnostic a message shows (quoteTyped() of the core shows
// at most 40 characters of a typed value). Together with the fixed words around them they stay
// under kMaxMessageLength.
constexpr std::size_t kLongestSource = 70;
constexpr std::size_t kLongestField = 60;
// The problem gets what the source and the field leave of the line, after "redundancy-cli: ",
// but never less than this.
constexpr std::size_t kShortestProblem = 100;
constexpr std::size_t kProgramPrefix = 16;

}  // namespace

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
