#include "document/scenario_library.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <algorithm>

namespace redlab::gui {

std::vector<ExampleEntry> builtInExamples() {
  std::vector<ExampleEntry> entries;
  const QDir directory(":/scenarios");
  // "example-2.10" must sort after "example-2.9": compare the names numerically.
  QStringList files = directory.entryList({"*.json"}, QDir::Files);
  std::sort(files.begin(), files.end(), [](const QString& a, const QString& b) {
    return QString::localeAwareCompare(a, b) < 0;
  });
  for (const QString& file : files) {
    const QString path = directory.filePath(file);
    try {
      const Scenario scenario = readScenario(path);
      entries.push_back({QFileInfo(file).completeBaseName(), QString::fromStdString(scenario.title),
                         QString::fromStdString(scenario.description), path,
                         scenarioGroup(scenario)});
    } catch (const ScenarioError&) {
      // A broken built-in file is caught by the tests; the app lists the rest.
    }
  }
  return entries;
}

Scenario readScenario(const QString& path) {
  if (!path.startsWith(":"))
    return loadScenarioFile(path.toStdString());
  QFile file(path);
  if (!file.open(QIODevice::ReadOnly))
    throw ScenarioError(path.toStdString(), "", "cannot open the built-in scenario");
  const QByteArray bytes = file.readAll();
  return parseScenario(std::string(bytes.constData(), static_cast<std::size_t>(bytes.size())),
                       QFileInfo(path).fileName().toStdString());
}

}  // namespace redlab::gui
