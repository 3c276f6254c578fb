// The "live" section of a scenario file (format version 2, docs/scenario-format.md): how the
// app's live loop follows the target in this scene (live_step.h).

#include "scenario/scenario_reader_detail.h"

namespace redlab::scenario_detail {

ScenarioLive readLive(const Field& field) {
  field.requireObject();
  field.allowOnly({"gain", "max_speed"});
  ScenarioLive live;
  // Both only need to be > 0, as checkLiveStepOptions() asks of the app's fields: a large K
  // makes the live arm snap to the target, but the speed limit keeps each step bounded.
  live.gain = optionalNumberAbove(field, "gain", 0.0, live.gain);
  live.maxSpeed = optionalNumberAbove(field, "max_speed", 0.0, live.maxSpeed);
  return live;
}

}  // namespace redlab::scenario_detail
