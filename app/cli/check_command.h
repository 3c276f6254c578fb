#pragma once
/// \file
/// The `check` command: a typed answer to a shipped exercise, judged by the core
/// (redlab/lesson/exercise_check.h).

#include <ostream>
#include <string>

namespace redlab::cli {

struct CheckOptions {
  std::string id{};      ///< The exercise, as `exercises` lists it: "problem-2.2a".
  std::string answer{};  ///< --answer: numbers "a, b, c" or a Jacobian "e11, e12; e21, e22".
  bool steps{false};     ///< --steps: also print the worked steps and the answer.
  bool json{false};
};

/// Checks the answer and prints right or wrong per component with its tolerance (text, or with
/// `json` one object {"id", "right", "components": [{"index", "right", "tolerance"}], "message"}
/// and, with `steps`, "steps" (each worked step's matrix by key) and "answer"). Returns kExitOk
/// when right, kExitWrongAnswer when wrong. Throws InputError for an unknown id or an answer
/// that cannot be read (the message names the problem).
int runCheckCommand(const CheckOptions& options, std::ostream& out);

}  // namespace redlab::cli
