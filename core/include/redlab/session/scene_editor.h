#pragma once
/// \file
/// Applies a SceneEdit to a scene held as plain data. It validates the edit against the scene
/// and either changes the scene completely or not at all; the session then brings what depends
/// on the scene (resolver, ghosts, trajectory) up to date from the effects it reports.

#include <string>

#include "redlab/session/scene_edit.h"
#include "redlab/session/session_types.h"

namespace redlab {

/// What an applied edit touched.
struct EditEffects {
  bool replaced{false};      ///< A new scene: everything starts again.
  bool arm{false};           ///< A new arm: everything sized by the joints starts again.
  bool structure{false};     ///< Method, parameters, tasks, cost or limits: rebuild the solvers.
  bool obstacleList{false};  ///< Obstacles added or removed.
  bool posture{false};       ///< A new live posture: every arm starts again from it.
  bool variants{false};      ///< Compare variants added or removed.
  bool plan{false};          ///< T, N, alpha or the integrator (a shown run is not re-run).
  bool path{false};          ///< The path of the run (a shown run is run again along it).
  bool start{false};         ///< The start posture of every planned run.
  bool live{false};          ///< The live loop's K or speed limit (nothing planned uses them).
  /// What the edit changed beyond what it asked, for the status line (N rounded up to a
  /// multiple of the circle's cycles, a circle shrunk into the reach); empty when nothing.
  std::string note{};
};

/// Applies `edit` to `scene`. On failure returns false, sets `error` (naming the field) and
/// leaves `scene` as it was. `scene.scenario.problem` is rebuilt where the tasks changed.
bool applyEdit(SceneSnapshot& scene, const SceneEdit& edit, EditEffects& effects,
               std::string& error);

/// The scenario's state of one switchable task: on or off, and its weight (the default a task
/// gets when switched on, if it is off).
bool taskEnabled(const Scenario& scenario, SessionTask task);
double taskWeight(const Scenario& scenario, SessionTask task);
/// The obstacle task's critical-point rule (the app's default when off).
CriticalPointRule criticalPointRule(const Scenario& scenario);
/// The recovery gain of `task`, k_q of the joint limits or k_r of the obstacles (the gain a
/// task gets when switched on, if it is off); 0 for the orientation task, which has none.
double recoveryGain(const Scenario& scenario, SessionTask task);

}  // namespace redlab
