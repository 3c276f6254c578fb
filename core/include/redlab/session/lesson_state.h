#pragma once
/// \file
/// Shows a lesson step's state (redlab/scenario/lesson.h) in a lab session: the scene as it
/// opens, with the step's method and parameters, its compare list only when the step asks for
/// it, its mode, and in trajectory mode the playback cursor at the sample nearest the step's
/// time. The scene is brought back with LabSession::restore(), which is not an edit: walking
/// through a lesson leaves nothing for an undo history to record.

#include <string>

#include "redlab/scenario/lesson.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/session_types.h"

namespace redlab {

class LabSession;

/// The session's mode for a lesson mode.
RunMode runModeOf(LessonMode mode);

/// The scene a step shows: `scene` as it opens (its initial posture, target and x-dot), with
/// the step's method, the "compare" list kept only when the step asks for it, and the step's
/// mode. Throws std::invalid_argument naming the field ("compare", "time", "method") when the
/// state does not fit the scene.
SceneSnapshot lessonSnapshot(const Scenario& scene, const LessonState& state);

/// Brings `session` to the state of a step of the lesson of `scene` (the scenario as it was
/// opened, which the session's own may have drifted from). Returns why not, or empty; on
/// failure the session may keep the state it reached. When the run is handed to a plan runner
/// (LabSession::planning()), the cursor is not set: call showLessonTime() once the run lands.
std::string applyLessonState(LabSession& session, const Scenario& scene, const LessonState& state);

/// Trajectory mode: the cursor to the sample nearest `time` (s). Returns why not, or empty.
std::string showLessonTime(LabSession& session, double time);

/// True when `session` shows the state of the step (the scene, the mode and, in trajectory
/// mode, the cursor at the sample nearest its time): false once the user left it (a drag, a
/// new method, the cursor moved).
bool showsLessonState(const LabSession& session, const Scenario& scene, const LessonState& state);

}  // namespace redlab
