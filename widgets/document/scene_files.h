#pragma once
/// \file
/// Writing the scene to disk: the scenario file that File > Open and the CLI read, and the
/// planned trajectory as the CLI's CSV. Each returns an empty string on success, else a
/// sentence that names the path and the problem; a failed write leaves an existing file as it
/// was.

#include <QString>

#include "redlab/scenario/scenario.h"

namespace redlab::gui {

class SceneDocument;

/// Writes toJson(scenario) to `path`.
QString writeScenarioFile(const Scenario& scenario, const QString& path);

/// Writes the document's planned trajectory with the CLI's columns (redlab/trajectory_csv.h):
/// a header and one row per step k = 1 ... N + 1. Refuses when no trajectory is planned.
QString writeTrajectoryCsvFile(const SceneDocument& document, const QString& path);

}  // namespace redlab::gui
