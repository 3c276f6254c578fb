#pragma once
/// \file
/// The `exercises` command: the exercises of the shipped lessons, by the id `check` accepts.

#include <ostream>

namespace redlab::cli {

/// Lists every exercise of the scenarios in the search path (listExercises()) with its id, the
/// scene it belongs to and its question (English), as aligned text or, with `json`, an array of
/// {"id", "scene", "answer", "question"} ("answer" is the kind: "joint_rates", "jacobian", ...).
/// Always returns kExitOk.
int runExercisesCommand(bool json, std::ostream& out);

}  // namespace redlab::cli
