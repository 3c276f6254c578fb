#pragma once
/// \file
/// The scenario files shipped in resources/scenarios, in the order listScenarioFiles() gives
/// them. The core and CLI tests both check the whole set; adding a file means adding it here.

#include <string>
#include <vector>

#include "redlab/scenario/scenario.h"

namespace redlab::samples {

inline const std::vector<std::string> kShippedScenarios = {"compare-joint-limits",
                                                           "compare-obstacle-avoidance",
                                                           "compare-pinv-dls",
                                                           "compare-priority-obstacle",
                                                           "compare-sdls-dls",
                                                           "compare-sns-dls",
                                                           "compare-task-priority",
                                                           "compare-wln-joint-limits",
                                                           "cyclic-repeatability",
                                                           "draw-a-path",
                                                           "example-2.2a",
                                                           "example-2.2b",
                                                           "example-2.3",
                                                           "example-2.4a",
                                                           "example-2.4b",
                                                           "example-2.5a",
                                                           "example-2.5b",
                                                           "example-2.6",
                                                           "example-2.7",
                                                           "example-2.8",
                                                           "example-2.9",
                                                           "polyline-around-obstacle",
                                                           "problem-2.1",
                                                           "problem-2.2a",
                                                           "problem-2.2b",
                                                           "problem-2.3",
                                                           "problem-2.4a",
                                                           "problem-2.4b",
                                                           "problem-2.5a",
                                                           "problem-2.5b",
                                                           "problem-2.6a",
                                                           "problem-2.6b",
                                                           "problem-2.7"};

/// A shipped scenario by name, loaded as the app and the CLI load it.
inline Scenario shipped(const std::string& name) {
  return loadScenarioFile(findScenario(name));
}

}  // namespace redlab::samples
