// redundancy-lab: the desktop app. Everything lives in MainWindow and the widgets library; main
// only reads the command line, which lets an instructor open a lesson straight away
// (redundancy-lab example-2.9 --trajectory) and lets the docs' screenshots be reproduced.
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>

#include <cstdio>

#include "main_window.h"
#include "scene_document.h"

namespace {

constexpr int kExitBadInput = 2;

int refuse(const QString& message) {
  std::fprintf(stderr, "redundancy-lab: %s\n", qPrintable(message));
  return kExitBadInput;
}

}  // namespace

int main(int argc, char** argv) {
  QApplication app(argc, argv);
  QApplication::setApplicationName("Redundancy Lab");
  QApplication::setOrganizationName("Redundancy Lab");
  Q_INIT_RESOURCE(scenarios);

  QCommandLineParser parser;
  parser.setApplicationDescription("Redundancy Lab: redundant planar manipulators, live.");
  parser.addHelpOption();
  parser.addPositionalArgument(
      "scenario", "A scenario file, or a built-in name such as example-2.9 (optional).");
  const QCommandLineOption trajectory("trajectory", "Plan the scenario's trajectory at start.");
  const QCommandLineOption at("at", "Show the trajectory at time <seconds>.", "seconds");
  const QCommandLineOption paused("paused", "Start with the loop paused.");
  const QCommandLineOption presentation("presentation", "Large lines and text for a projector.");
  parser.addOptions({trajectory, at, paused, presentation});
  parser.process(app);

  redlab::gui::MainWindow window;
  redlab::gui::SceneDocument& document = window.document();
  const QStringList positional = parser.positionalArguments();
  if (positional.size() > 1)
    return refuse("give at most one scenario");
  if (!positional.isEmpty()) {
    QString path = positional.front();
    // A name that is not a file is a built-in scenario ("example-2.9" has no suffix to strip:
    // its ".9" is part of the name).
    if (!QFileInfo::exists(path))
      path = ":/scenarios/" + (path.endsWith(".json") ? path.chopped(5) : path) + ".json";
    const QString problem = window.openScenario(path);
    if (!problem.isEmpty())
      return refuse(problem);
  }
  if (parser.isSet(trajectory) || parser.isSet(at)) {
    const QString problem = document.planTrajectory();
    if (!problem.isEmpty())
      return refuse("--trajectory: " + problem);
  }
  if (parser.isSet(at)) {
    bool ok = false;
    const double seconds = parser.value(at).toDouble(&ok);
    const redlab::TrajectoryPlan& plan = document.scenario().plan;
    if (!ok || !(seconds >= 0.0 && seconds <= plan.period))
      return refuse(QString("--at: needs a time from 0 to T = %1 s, got \"%2\"")
                        .arg(plan.period)
                        .arg(parser.value(at)));
    document.setCursor(static_cast<int>(std::lround(seconds / plan.period * plan.intervals)));
  }
  if (parser.isSet(presentation))
    window.setPresentation(true);
  document.setRunning(!parser.isSet(paused) && document.mode() == redlab::gui::RunMode::Live);
  window.show();
  return app.exec();
}
