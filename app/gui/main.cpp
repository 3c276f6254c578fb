// redundancy-lab: the desktop app. Everything lives in MainWindow and the widgets library; main
// only reads the command line, which lets an instructor open a lesson straight away
// (redundancy-lab example-2.9 --trajectory) and lets the docs' screenshots be reproduced.
#include <QApplication>
#include <QCommandLineParser>
#include <QCoreApplication>
#include <QFileInfo>
#include <QStringList>

#include <cmath>
#include <cstdio>
#include <optional>

#include "document/scene_document.h"
#include "main_window.h"

namespace {

constexpr int kExitBadInput = 2;

// The options, declared once for the parse without a display and the one with the window.
struct Options {
  QCommandLineOption help{QStringList{"h", "help", "?"}, "Show this help and exit."};
  QCommandLineOption trajectory{"trajectory", "Plan the scenario's trajectory at start."};
  QCommandLineOption at{"at", "Show the trajectory at time <seconds>.", "seconds"};
  QCommandLineOption paused{"paused", "Start with the loop paused."};
  QCommandLineOption presentation{"presentation", "Large lines and text for a projector."};
};

void describe(QCommandLineParser& parser, const Options& options) {
  parser.setApplicationDescription("Redundancy Lab: redundant planar manipulators, live.");
  parser.addPositionalArgument(
      "scenario", "A scenario file, or a built-in name such as example-2.9 (optional).");
  parser.addOptions(
      {options.help, options.trajectory, options.at, options.paused, options.presentation});
}

// The file a scenario argument names: the file if there is one, else the built-in scenario of
// that name ("example-2.9" has no suffix to strip: its ".9" is part of the name). Empty, with
// `problem` set, when it is neither.
QString scenarioPath(const QString& argument, QString& problem) {
  // A link that leads nowhere but to itself is not "no such file": the reader says what it is.
  if (QFileInfo::exists(argument) || QFileInfo(argument).isSymLink())
    return argument;
  const QString name = argument.endsWith(".json") ? argument.chopped(5) : argument;
  const QString builtIn = ":/scenarios/" + name + ".json";
  if (!name.contains('/') && QFileInfo::exists(builtIn))
    return builtIn;
  // A path is a file that is not there; a bare name may have been meant as a built-in one.
  problem = name.contains('/') || argument.endsWith(".json")
                ? QString("cannot open %1: there is no such file").arg(argument)
                : QString(
                      "there is no file and no built-in scenario named %1 (the Examples tab "
                      "lists the built-in ones)")
                      .arg(argument);
  return {};
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication::setApplicationName("Redundancy Lab");
  QCoreApplication::setOrganizationName("Redundancy Lab");

  // The command line is read before QApplication exists: --help and a mistyped option must
  // answer in a terminal without a display, where QApplication aborts.
  QStringList arguments;
  for (int i = 0; i < argc; ++i)
    arguments << QString::fromLocal8Bit(argv[i]);
  const Options options;
  QCommandLineParser parser;
  describe(parser, options);
  const bool parsed = parser.parse(arguments);
  if (!parsed || parser.isSet(options.help) || parser.positionalArguments().size() > 1) {
    // The help text names the program from the application's arguments; a QCoreApplication
    // needs no display.
    QCoreApplication console(argc, argv);
    if (parsed && parser.isSet(options.help)) {
      std::fputs(qPrintable(parser.helpText()), stdout);
      return 0;
    }
    const QString problem = parsed ? QString("give at most one scenario") : parser.errorText();
    std::fprintf(stderr, "redundancy-lab: %s (redundancy-lab --help lists the options)\n",
                 qPrintable(problem));
    return kExitBadInput;
  }

  QApplication app(argc, argv);
  Q_INIT_RESOURCE(scenarios);

  // From here on a problem does not stop the app: launched from a desktop, a message on stderr
  // and no window would look like nothing happened. The window opens with the default scene
  // (or the scenario, if that loaded) and the problems in one message over it.
  redlab::gui::MainWindow window;
  redlab::gui::SceneDocument& document = window.document();
  QStringList problems;
  bool scenarioLoaded = true;
  const QStringList positional = parser.positionalArguments();
  if (!positional.isEmpty()) {
    QString problem;
    const QString path = scenarioPath(positional.front(), problem);
    if (!path.isEmpty())
      problem = window.openScenario(path);
    if (!problem.isEmpty()) {
      problems << problem;
      scenarioLoaded = false;
    }
  }
  // --at is checked against the scenario's period before anything is planned.
  std::optional<double> atSeconds;
  if (scenarioLoaded && parser.isSet(options.at)) {
    bool ok = false;
    const double seconds = parser.value(options.at).toDouble(&ok);
    const double period = document.scenario().plan.period;
    if (ok && seconds >= 0.0 && seconds <= period)
      atSeconds = seconds;
    else
      problems << QString("--at: needs a time from 0 to T = %1 s, got \"%2\"")
                      .arg(period)
                      .arg(parser.value(options.at));
  }
  // --trajectory and --at ask about the scenario given; without it they would plan the default
  // scene, which nobody asked for.
  const bool planAsked = scenarioLoaded && (parser.isSet(options.trajectory) || atSeconds);
  // Opening a scene with a trajectory plans it already (up to kMaxAutoReplanIntervals).
  if (planAsked && !document.trajectory() && !document.planning()) {
    const QString problem = document.planTrajectory();
    if (!problem.isEmpty())
      problems << "--trajectory: " + problem;
  }
  if (atSeconds) {
    const auto showTime = [&document, seconds = *atSeconds] {
      const redlab::TrajectoryPlan& plan = document.scenario().plan;
      // Without a run (the plan failed or was cancelled) the status line says why.
      if (document.trajectory())
        document.setCursor(static_cast<int>(std::lround(seconds / plan.period * plan.intervals)));
    };
    if (!document.planning()) {
      showTime();
    } else {
      // A long plan delivers its run later, from its worker thread.
      auto* once = new QObject(&window);
      QObject::connect(&document, &redlab::gui::SceneDocument::planningChanged, once,
                       [once, showTime](bool planning) {
                         if (planning)
                           return;
                         showTime();
                         once->deleteLater();
                       });
    }
  }
  if (parser.isSet(options.presentation))
    window.setPresentation(true);
  // A plan asked for opens paused on its run: a long one lands later, while the mode is still
  // live, and would start playing from there.
  document.setRunning(!parser.isSet(options.paused) && !planAsked &&
                      document.mode() == redlab::gui::RunMode::Live);
  window.show();
  if (!problems.isEmpty()) {
    // Also on stderr, for whoever started the app from a terminal or a script.
    for (const QString& problem : problems)
      std::fprintf(stderr, "redundancy-lab: %s\n", qPrintable(problem));
    window.showCommandLineProblem(problems.join("\n"));
  }
  return app.exec();
}
