#include "document/scene_files.h"

#include <QDir>
#include <QSaveFile>

#include <sstream>
#include <string>

#include "document/scene_document.h"
#include "redlab/motion/trajectory_csv.h"

namespace redlab::gui {
namespace {

// QSaveFile writes a temporary file and renames it only when everything was written, so a
// full disk or a lost mount never truncates the previous version of the file.
QString writeText(const std::string& text, const QString& path, const QString& what) {
  const QString shown = QDir::toNativeSeparators(path);
  QSaveFile file(path);
  if (!file.open(QIODevice::WriteOnly))
    return QString("Could not write the %1 to %2: %3").arg(what, shown, file.errorString());
  const auto size = static_cast<qint64>(text.size());
  if (file.write(text.data(), size) != size || !file.commit())
    return QString("Could not write the %1 to %2: %3").arg(what, shown, file.errorString());
  return {};
}

}  // namespace

QString writeScenarioFile(const Scenario& scenario, const QString& path) {
  return writeText(toJson(scenario), path, "scene");
}

QString writeTrajectoryCsvFile(const SceneDocument& document, const QString& path) {
  if (!document.trajectory())
    return QString("Nothing to export to %1: plan a trajectory first (Run > Plan trajectory)")
        .arg(QDir::toNativeSeparators(path));
  std::ostringstream csv;
  writeTrajectoryCsv(document.model(), document.scenario().problem.space, *document.trajectory(),
                     csv);
  return writeText(csv.str(), path, "trajectory");
}

}  // namespace redlab::gui
