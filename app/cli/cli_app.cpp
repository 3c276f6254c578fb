#include "cli/cli_app.h"

#include <chrono>
#include <csignal>
#include <exception>
#include <optional>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "cli/argument_check.h"
#include "cli/check_command.h"
#include "cli/examples_command.h"
#include "cli/exercises_command.h"
#include "cli/exit_codes.h"
#include "cli/input_error.h"
#include "cli/lesson_command.h"
#include "cli/message_text.h"
#include "cli/methods_command.h"
#include "cli/number_parsing.h"
#include "cli/output_file.h"
#include "cli/parameter_flags.h"
#include "cli/printable_output.h"
#include "cli/rates_command.h"
#include "cli/rates_options.h"
#include "cli/rates_outcome.h"
#include "cli/run_command.h"
#include "cli/run_options.h"
#include "cli/run_progress.h"
#include "redlab/methods/velocity_resolver.h"
#include "redlab/scenario/scenario.h"
#include "redlab/text/number_format.h"

namespace redlab::cli {
namespace {

// Lists stay text for buildRatesRequest(); recording presence separately lets it tell an
// absent flag from an empty value.
void addTextOption(CLI::App& command, const std::string& name, const std::string& typeName,
                   std::optional<std::string>& target, const std::string& description) {
  command
      .add_option_function<std::string>(
          name, [&target](const std::string& value) { target = value; }, description)
      ->type_name(typeName);
}

std::string methodKeys() {
  std::string keys;
  for (const MethodInfo& info : methodCatalogue())
    keys += (keys.empty() ? "" : "|") + std::string(info.key);
  return keys;
}

// "augmented, config, ...": the methods that resolve an additional task (--extra, --zdot).
std::string taskMethodKeys() {
  std::string keys;
  for (const MethodInfo& info : methodCatalogue())
    if (info.usesTasks)
      keys += (keys.empty() ? "" : ", ") + std::string(info.key);
  return keys;
}

// The flags of the method parameters (parameter_flags.h), those listed before --extra and
// --zdot or those after them.
void addParameterOptions(CLI::App& command, RatesOptions& options, bool afterTaskFlags) {
  for (const ParameterFlag& flag : parameterFlags()) {
    if (flag.afterTaskFlags != afterTaskFlags)
      continue;
    const std::string key = flag.key;
    command
        .add_option_function<std::string>(
            "--" + key,
            [&options, key](const std::string& value) { options.parameters[key] = value; },
            parameterFlagHelp(key))
        ->type_name(flag.typeName);
  }
}

CLI::App* addRatesCommand(CLI::App& app, RatesOptions& options) {
  CLI::App* rates = app.add_subcommand(
      "rates", "Joint rates q-dot that produce the end-effector rate x-dot (Sec. 2.2)");
  rates
      ->add_option("--arm", options.arm,
                   "Preset arm PRR (Example 2.1) or RRP, or a scenario (name or file) whose arm "
                   "and initial posture (the default --q) are used")
      ->capture_default_str();
  rates->add_option("--task", options.task, "Task space: position (m = 2) or pose (m = 3)")
      ->capture_default_str();
  rates->add_option("--method", options.method, "Method: " + methodKeys())->capture_default_str();
  addTextOption(*rates, "--q", "LIST", options.q,
                "Joint positions, one per joint (m or rad), e.g. 0.25,pi/12,pi/3 [required]");
  addTextOption(*rates, "--xdot", "LIST", options.xdot,
                "Desired task rate x-dot, e.g. 0.5,0 [required]");
  addParameterOptions(*rates, options, /*afterTaskFlags=*/false);
  addTextOption(
      *rates, "--extra", "TASK", options.extra,
      taskMethodKeys() + ": additional task, orientation (Example 2.3) or joints (z = q)");
  addTextOption(
      *rates, "--zdot", "LIST", options.zdot,
      taskMethodKeys() + ": desired rate of the additional task (default zeros), e.g. pi/12");
  addParameterOptions(*rates, options, /*afterTaskFlags=*/true);
  rates->add_flag("--verbose", options.verbose, "Also print the method's matrices (4 decimals)");
  rates->add_flag("--json", options.json, "Print one JSON object instead of text");
  rates->footer(
      "Numbers may be written as 0.25, -1e-3, pi, pi/12, -pi/2 or 2*pi/3; like every number of "
      "a scenario file, none may exceed " +
      formatNumber(kLargestInputMagnitude) +
      " in magnitude.\n"
      "A joint rate above " +
      formatNumber(kLargestPlausibleJointRate) +
      " rad/s or m/s is reported with a warning (on stderr, or in \"warnings\" with --json): "
      "the posture is (nearly) singular for the method.\n"
      "Exit codes: 0 ok, 2 bad input, 3 the method failed at this posture.");
  return rates;
}

// --steps is read as text and converted by parseWholeNumberFlag() after parsing: CLI11's own
// integer conversion reads 010 as octal and 0x10 as hex, refuses 1e3 and turns '' into 0.
CLI::App* addRunCommand(CLI::App& app, RunOptions& options, std::optional<std::string>& steps) {
  CLI::App* run = app.add_subcommand(
      "run", "Run a scenario's whole trajectory (Sec. 2.3) and check every step with Box2D");
  run->add_option("scenario", options.scenario,
                  "Scenario name (see 'examples', e.g. example-2.6) or path to a .json file")
      ->required();
  run->add_flag("--json", options.json,
                "Print one JSON object instead of the summary (an array of them, the scene's "
                "first, for a file with compare variants)");
  addTextOption(*run, "--csv", "FILE", options.csv,
                "Write one row per recorded step (t, q, q-dot, x, x-dot, planned x-dot, path "
                "deviation, active tasks; with sns also the task scale and the saturated "
                "joints) to FILE, as the run goes (the scene's own run). FILE is replaced only "
                "when the run is complete; '-' writes to standard output (the report then goes "
                "to stderr)");
  addTextOption(*run, "--integrator", integratorChoices("|"), options.integrator,
                "Replace the scenario's integrator");
  addTextOption(*run, "--steps", "N", steps,
                "Replace the scenario's number of intervals N: a whole number from 1 to " +
                    std::to_string(kMaxPlanIntervals) +
                    ", written in decimal as in a file (1000, 1e3 and 1000.0 are the same; 010 "
                    "is ten; 0x10 and 10.5 are refused)");
  run->footer(
      "The collision check uses Box2D with the default options: capsule links 0.02 m thick "
      "against each obstacle's body (its body_radius, by default r_o - 0.02 m); the report "
      "also counts the steps with a link inside a surface of influence r_o. A file with compare "
      "variants runs each of them on the same plan and reports them one after the other.\n"
      "A run projected to take over " +
      formatDuration(std::chrono::duration<double>(RunProgressSettings{}.announceAbove).count()) +
      " says so on stderr after " +
      formatDuration(std::chrono::duration<double>(RunProgressSettings{}.estimateAfter).count()) +
      "; Ctrl+C stops it cleanly.\n"
      "Exit codes: 0 ok (also when the target is not reached; the report says so), 1 the CSV "
      "could not be written, 2 bad input, 3 the method failed during the run (the scene's or a "
      "variant's), " +
      std::to_string(exitCodeForSignal(SIGINT)) + " stopped by Ctrl+C (" +
      std::to_string(exitCodeForSignal(SIGTERM)) + " by SIGTERM).");
  return run;
}

CLI::App* addCheckCommand(CLI::App& app, CheckOptions& options) {
  CLI::App* check = app.add_subcommand(
      "check", "Check an answer to a lesson's exercise (see 'exercises') against the core's own");
  check->add_option("id", options.id, "Exercise id, e.g. problem-2.2a")->required();
  check
      ->add_option("--answer", options.answer,
                   "The answer: numbers 'a, b, c' (pi/12 and 2*pi/3 are numbers too), or for a "
                   "Jacobian expressions in q1..qn, l1..ln and pi, rows separated by ';'")
      ->type_name("TEXT")
      ->required();
  check->add_flag("--steps", options.steps,
                  "Also print the worked steps (the method's matrices at the scene's posture) "
                  "and the answer");
  check->add_flag("--json", options.json, "Print one JSON object");
  check->footer(
      "A number is right within 1e-3 in its unit (a whole number exactly); a Jacobian entry is "
      "right when it agrees with the core's J_e within 1e-3 (relative beyond 1) at 20 random "
      "postures and link lengths, so any equal form is right.\n"
      "Exit codes: 0 right, 2 bad input (an unknown exercise or an answer that cannot be read), "
      "4 wrong.");
  return check;
}

// One line under kMaxMessageLength, whatever the pieces were: the parts that quote input are
// shortened where they are made, and this is the last guard.
int reportBadInput(std::ostream& err, const std::string& problem) {
  const std::string prefix = std::string(kProgram) + ": ";
  // With the newline, the line stays under kMaxMessageLength.
  err << prefix << elideMiddle(singleLine(problem), kMaxMessageLength - prefix.size() - 2) << '\n';
  return kExitBadInput;
}

int runCommand(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  try {
    CLI::App app{"Redundancy Lab: velocity-level redundancy resolution of planar arms", kProgram};
    app.footer("Run '" + std::string(kProgram) +
               " COMMAND --help' for the options of a command.\n"
               "Exit codes: 0 ok, 2 bad input, 3 the method failed, 4 the answer is wrong "
               "(check).");
    RatesOptions ratesOptions;
    CLI::App* rates = addRatesCommand(app, ratesOptions);
    RunOptions runOptions;
    std::optional<std::string> steps;
    CLI::App* run = addRunCommand(app, runOptions, steps);
    bool examplesJson = false;
    CLI::App* examples = app.add_subcommand(
        "examples", "List the shipped scenarios, by the name 'run' accepts, with their titles");
    examples->add_flag("--json", examplesJson, "Print a JSON array");
    bool methodsJson = false;
    CLI::App* methods =
        app.add_subcommand("methods", "List the method keys, titles and equation numbers");
    methods->add_flag("--json", methodsJson, "Print a JSON array");
    std::string lessonScenario;
    bool lessonJson = false;
    CLI::App* lesson = app.add_subcommand(
        "lesson", "Print a scenario's lesson step by step, with the figures each step shows");
    lesson
        ->add_option("scenario", lessonScenario,
                     "Scenario name (see 'examples', e.g. example-2.6) or path to a .json file")
        ->required();
    lesson->add_flag("--json", lessonJson, "Print one JSON object instead of text");
    lesson->footer(
        "Each step: its title and text, the state it shows (mode, t, method and parameters, "
        "view, highlights, what to watch), its exercise, and its figures: q, x, x^d and "
        "|x - x^d| (mm) of the run with the step's method at the instant nearest t; q-dot of "
        "the velocity section in rates mode; q and x at the initial posture in live mode.\n"
        "Exit codes: 0 ok, 2 bad input (a name not found, a file that does not load, a scene "
        "without a lesson).");
    bool exercisesJson = false;
    CLI::App* exercises = app.add_subcommand(
        "exercises",
        "List the lessons' exercises, by the id 'check' accepts, with their questions");
    exercises->add_flag("--json", exercisesJson, "Print a JSON array");
    CheckOptions checkOptions;
    CLI::App* check = addCheckCommand(app, checkOptions);
    app.require_subcommand(0, 1);

    if (const std::optional<std::string> mistake = findArgumentMistake(app, args))
      return reportBadInput(err, *mistake);
    try {
      // CLI11 consumes its argument vector from the back.
      app.parse(std::vector<std::string>(args.rbegin(), args.rend()));
    } catch (const CLI::CallForHelp& help) {
      return app.exit(help, out, err);
    } catch (const CLI::CallForAllHelp& help) {
      return app.exit(help, out, err);
    } catch (const CLI::ParseError& error) {
      return reportBadInput(err, describeParseError(app, error));
    }
    if (steps)
      runOptions.steps =
          static_cast<int>(parseWholeNumberFlag("--steps", *steps, 1, kMaxPlanIntervals));

    if (rates->parsed())
      return runRatesCommand(ratesOptions, out, err);
    if (run->parsed())
      return runRunCommand(runOptions, out, err);
    if (examples->parsed())
      return runExamplesCommand(examplesJson, out);
    if (methods->parsed())
      return runMethodsCommand(methodsJson, out);
    if (lesson->parsed())
      return runLessonCommand(lessonScenario, lessonJson, out);
    if (exercises->parsed())
      return runExercisesCommand(exercisesJson, out);
    if (check->parsed())
      return runCheckCommand(checkOptions, out);
    return reportBadInput(err,
                          "a command is required: run, examples, rates, methods, lesson, "
                          "exercises or check (see --help)");
  } catch (const InputError& error) {
    return reportBadInput(err, error.what());
  } catch (const ScenarioError& error) {
    // "file:line:column: field: problem", like a compiler's diagnostic, each part shortened.
    return reportBadInput(err, compactScenarioMessage(error));
  } catch (const std::invalid_argument& error) {
    // The core rejects sizes and values the checks above should have caught; it is still the
    // input that is wrong, so it is reported as such.
    return reportBadInput(err, error.what());
  } catch (const OutputError& error) {
    // The command line was right; the disk or the device was not.
    err << kProgram << ": " << elideMiddle(singleLine(error.what()), kMaxMessageLength - 20)
        << '\n';
    return kExitWriteFailed;
  } catch (const std::exception& error) {
    err << kProgram << ": internal error: " << elideMiddle(singleLine(error.what()), 200) << '\n';
    return kExitInternalError;
  } catch (...) {
    err << kProgram << ": internal error\n";
    return kExitInternalError;
  }
}

}  // namespace

int runCli(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  // Titles, paths and lesson texts come from files; whatever they hold, the terminal gets
  // UTF-8 without control characters. stderr's lines are made one printable line where each is
  // written (singleLine()).
  PrintableOutput printable(out);
  return runCommand(args, printable.stream(), err);
}

}  // namespace redlab::cli
