#pragma once
// Small helpers the session tests share: a shipped scenario by name, frames of the clock.

#include <string>

#include "redlab/kinematics/kinematics.h"
#include "redlab/scenario/scenario.h"
#include "redlab/session/lab_session.h"

namespace redlab::testing {

inline Scenario shippedScenario(const std::string& name) {
  return loadScenarioFile(findScenario(name));
}

inline void runFrames(LabSession& session, int frames) {
  for (int k = 0; k < frames; ++k)
    session.step();
}

/// The message `id` of the run summary the status line shows, or nullptr when it says none.
inline const RunMessage* said(const LabSession& session, RunMessageId id) {
  for (const RunMessage& message : session.runSummary())
    if (message.id == id)
      return &message;
  return nullptr;
}

/// Distance of the shown end-effector position from `point` (m).
inline double tipDistance(const LabSession& session, const Eigen::Vector2d& point) {
  return (session.endEffector().head<2>() - point).norm();
}

}  // namespace redlab::testing
