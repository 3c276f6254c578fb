#pragma once
/// \file
/// The `lesson` command: a scenario's lesson step by step, with the figures each step's state
/// shows (the core's lessonFigures(), lesson/lesson_figures.h), for an instructor preparing a
/// class or a script checking a lesson.

#include <ostream>
#include <string>

namespace redlab::cli {

/// Prints the lesson of the scenario `nameOrPath` (a name as `run` takes it, or a file): per
/// step "Step k of M: title", its text, its state (mode, t, method and parameters, view,
/// highlights, watch), its exercise and its figures; with `json` one object {"name",
/// "title", "steps": [{"title", "text", "state", "figures", ...}]}. Throws ScenarioError for a
/// name that is not found or a file that does not load, InputError for a scene without a
/// lesson (both exit 2 through runCli()). Returns kExitOk.
int runLessonCommand(const std::string& nameOrPath, bool json, std::ostream& out);

}  // namespace redlab::cli
