#pragma once
/// \file
/// Keeps every message of redundancy-cli one short line, whatever the user typed: a 5000-digit
/// number, a path of 4000 characters or a control character must not turn a diagnostic into a
/// screenful.

#include <cstddef>
#include <string>
#include <string_view>

#include "redlab/text/message_text.h"

namespace redlab {
class ScenarioError;
}

namespace redlab::cli {

/// The longest line redundancy-cli writes to stderr, the program's name included.
inline constexpr std::size_t kMaxMessageLength = 300;

/// A ScenarioError as "source[:line:column]: field: problem" with each part shortened, so a
/// long path or field still leaves room for the problem.
std::string compactScenarioMessage(const ScenarioError& error);

}  // namespace redlab::cli
