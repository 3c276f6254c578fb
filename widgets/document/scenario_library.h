#pragma once
/// \file
/// The book's examples and problems built into the app (resources/scenarios.qrc), so that the
/// example browser works on a classroom machine with nothing but the executable.

#include <QString>

#include <vector>

#include "redlab/scenario/scenario.h"
#include "redlab/scenario/scenario_group.h"

namespace redlab::gui {

/// One entry of the example browser.
struct ExampleEntry {
  QString name;         ///< File stem, e.g. "example-2.9".
  QString title;        ///< One line for the list.
  QString description;  ///< What to watch for.
  QString resource;     ///< ":/scenarios/example-2.9.json"
  /// Its group in the list, scenarioGroup() of the scenario.
  ScenarioGroup group{ScenarioGroup::Other};
};

/// The built-in scenarios in the chapter's order (examples, then problems). Entries that fail
/// to parse are left out (the tests make sure none does).
std::vector<ExampleEntry> builtInExamples();

/// Reads and parses a scenario from a Qt resource or file path. Throws ScenarioError.
Scenario readScenario(const QString& path);

}  // namespace redlab::gui
