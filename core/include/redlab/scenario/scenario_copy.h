#pragma once
/// \file
/// A scene saved under a name of its own: the name a file's stem gives under the format's
/// rule for "name", and what a scene that began as a built-in example becomes when it is saved
/// to a file, so that the copy never passes for the example it came from.

#include <string>

#include "redlab/scenario/scenario.h"

namespace redlab {

/// The scenario name closest to a file's stem that the format accepts (1 to 64 letters,
/// digits, '.', '-' and '_', not starting with '.'): each run of other characters becomes one
/// '-', leading dots and dashes go, and the rest is cut at 64 characters. A stem that leaves
/// nothing gives "scene". A stem that is a name already is returned as it is.
std::string scenarioNameForFile(const std::string& fileStem);

/// `scene`, which began as the built-in `example`, as it is saved to the file whose stem is
/// `fileStem`: named scenarioNameForFile(fileStem), titled "<name> (based on <the example's
/// title>)", and its arm named "custom n-joint arm" when it is no longer the example's arm
/// (joint types, lengths or limits). Everything else, the lesson included, is the scene's.
Scenario copyOfExample(const Scenario& scene, const Scenario& example, const std::string& fileStem);

/// The arm name copyOfExample() gives an arm of `joints` joints edited away from the example's.
std::string customArmName(int joints);

}  // namespace redlab
