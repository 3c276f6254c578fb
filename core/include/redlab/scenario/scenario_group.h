#pragma once
/// \file
/// The groups a list of scenarios is shown in (the app's Examples tab): the book's examples,
/// its problems, the comparisons of methods and the scenes about paths. A scenario's group is
/// read from its name and contents here and nowhere else.

#include <vector>

#include "redlab/scenario/scenario.h"

namespace redlab {

/// A group of scenarios, in the order a list shows them.
enum class ScenarioGroup {
  Examples,  ///< The chapter's worked examples, "example-2.x".
  Problems,  ///< The chapter's problems, "problem-2.x".
  Compare,   ///< Methods side by side on one plan (compare variants).
  Paths,     ///< A run along a path other than a straight line (polyline, circle).
  Other,     ///< None of these: a scene of the user's own.
};

/// Every group, in list order.
const std::vector<ScenarioGroup>& scenarioGroups();

/// The heading a list gives the group: "Book examples", "Problems", ...
const char* scenarioGroupTitle(ScenarioGroup group);

/// The group of `scenario`. The book's own come first, by name ("example-", "problem-"); of
/// the rest, a run along a path is a path scene even when it compares methods on it (a circle's
/// drift is its question), then a scene with compare variants is a comparison.
ScenarioGroup scenarioGroup(const Scenario& scenario);

}  // namespace redlab
