// A lesson step's state shown in a lab session: the scene as it opens, changed by the step's
// fields through the same edits a user makes (so a new method takes joint-limit avoidance
// along in the form that method needs, Sec. 2.4.1), then brought in with restore(), which
// records nothing.
#include "redlab/session/lesson_state.h"

#include <cmath>
#include <stdexcept>

#include "redlab/session/lab_session.h"
#include "redlab/session/scene_editor.h"
#include "redlab/text/number_format.h"

namespace redlab {
namespace {

// Applies one edit to `scene` or throws its refusal, headed by the lesson field it came from.
void applyOrThrow(SceneSnapshot& scene, const SceneEdit& edit, const char* field) {
  EditEffects effects;
  std::string error;
  if (!applyEdit(scene, edit, effects, error))
    throw std::invalid_argument(std::string(field) + ": " + error);
}

// The sample of `run` nearest `time`; the samples' times rise with k.
int nearestSample(const TrajectoryResult& run, double time) {
  int best = 0;
  double bestGap = std::abs(run.history.time(0) - time);
  for (int k = 1; k < run.size(); ++k) {
    const double gap = std::abs(run.history.time(k) - time);
    if (gap < bestGap) {
      best = k;
      bestGap = gap;
    }
  }
  return best;
}

RunMode stateMode(const Scenario& scene, const LessonState& state) {
  return runModeOf(lessonMode(scene, state));
}

}  // namespace

RunMode runModeOf(LessonMode mode) {
  switch (mode) {
    case LessonMode::Live:
      return RunMode::Live;
    case LessonMode::Rates:
      return RunMode::Rates;
    case LessonMode::Trajectory:
      break;
  }
  return RunMode::Trajectory;
}

SceneSnapshot lessonSnapshot(const Scenario& scene, const LessonState& state) {
  SceneSnapshot shown;
  applyOrThrow(shown, edit::LoadScene{scene}, "scene");
  if (state.method) {
    if (state.method->method != shown.scenario.problem.settings.method)
      applyOrThrow(shown, edit::SetMethod{state.method->method}, "method");
    applyOrThrow(shown, edit::SetSettings{*state.method}, "method");
  }
  if (state.compare && shown.scenario.variants.empty())
    throw std::invalid_argument("compare: the scene has no \"compare\" list to show");
  // Hidden, not dropped: Save during the step still writes the file's compare list. A scene
  // without one keeps the default, so that its steps match the scene as it opened.
  shown.compareShown = state.compare || shown.scenario.variants.empty();
  shown.mode = stateMode(scene, state);
  // A time the scene no longer has (T shortened in the app after the lesson was read) shows the
  // run's nearest sample, its end: the step still shows what it can.
  return shown;
}

std::string applyLessonState(LabSession& session, const Scenario& scene, const LessonState& state) {
  SceneSnapshot shown;
  try {
    shown = lessonSnapshot(scene, state);
  } catch (const std::exception& problem) {
    return problem.what();
  }
  const RunMode mode = shown.mode;
  // Stepping between two steps of one scene that differ only in the time keeps the run.
  SceneSnapshot current = session.snapshot();
  const bool same = sameSnapshot(current, shown) &&
                    (mode != RunMode::Trajectory || session.trajectory() || session.planning());
  if (!same) {
    if (std::string problem = session.restore(shown); !problem.empty())
      return problem;
  }
  if (std::string problem = session.setMode(mode); !problem.empty())
    return problem;
  if (mode != RunMode::Trajectory)
    return {};
  // A step shows one moment of the run; the class plays on from it with Space.
  session.setRunning(false);
  if (session.planning())
    return {};
  return showLessonTime(session, state.time.value_or(0.0));
}

std::string showLessonTime(LabSession& session, double time) {
  const auto& run = session.trajectory();
  if (!run || run->size() == 0)
    return "time: there is no planned run to show t = " + formatNumber(time) + " s of";
  session.setCursor(nearestSample(*run, time));
  return {};
}

bool showsLessonState(const LabSession& session, const Scenario& scene, const LessonState& state) {
  SceneSnapshot shown;
  try {
    shown = lessonSnapshot(scene, state);
  } catch (const std::exception&) {
    return false;
  }
  if (!sameSnapshot(session.snapshot(), shown))
    return false;
  if (shown.mode != RunMode::Trajectory)
    return true;
  const auto& run = session.trajectory();
  return run && run->size() > 0 &&
         session.cursor() == nearestSample(*run, state.time.value_or(0.0));
}

}  // namespace redlab
