#include "cli/argument_check.h"

#include <algorithm>
#include <map>

#include <CLI/CLI.hpp>

#include "cli/cli_app.h"
#include "cli/message_text.h"

namespace redlab::cli {
namespace {

// A suggestion only for a near miss: "rate" or "rtes" for rates, not "solve" for run.
constexpr std::size_t kFarthestSuggestion = 2;

bool looksLikeFlag(const std::string& arg) {
  // Single-dash arguments are values: -0.5 and -pi/2 are numbers. -h is CLI11's help flag.
  return arg.rfind("--", 0) == 0 || arg == "-h";
}

std::vector<const CLI::App*> commands(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

std::string commandList(const CLI::App& app) {
  const std::vector<const CLI::App*> all = commands(app);
  std::string list;
  for (std::size_t i = 0; i < all.size(); ++i)
    list += (i == 0 ? "" : i + 1 == all.size() ? " or " : ", ") + all[i]->get_name();
  return list;
}

std::optional<std::string> closest(const std::string& word,
                                   const std::vector<std::string>& candidates) {
  std::optional<std::string> best;
  std::size_t bestDistance = kFarthestSuggestion + 1;
  // Long words are cut first: nothing this program knows is longer, and the cost stays small.
  const std::string head = word.substr(0, 64);
  for (const std::string& candidate : candidates) {
    const std::size_t distance = editDistance(head, candidate);
    if (distance < bestDistance) {
      bestDistance = distance;
      best = candidate;
    }
  }
  return best;
}

std::vector<std::string> longFlags(const CLI::App& command) {
  std::vector<std::string> flags;
  for (const CLI::Option* option : command.get_options())
    for (const std::string& name : option->get_lnames())
      flags.push_back("--" + name);
  return flags;
}

const CLI::App* findCommand(const CLI::App& app, const std::string& name) {
  for (const CLI::App* command : commands(app))
    if (command->get_name() == name)
      return command;
  return nullptr;
}

std::string seeHelp(const std::string& command) {
  return " (see " + std::string(kProgram) + (command.empty() ? "" : " " + command) + " --help)";
}

// The flags of one command: a value forgotten, or a flag given twice.
std::optional<std::string> findFlagMistake(const CLI::App& command,
                                           const std::vector<std::string>& args) {
  std::map<const CLI::Option*, int> seen;
  for (std::size_t i = 1; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "--")
      break;  // what follows is positional
    if (!looksLikeFlag(arg))
      continue;
    const std::size_t equals = arg.find('=');
    const std::string name = arg.substr(0, equals);
    const CLI::Option* option = command.get_option_no_throw(name);
    if (option == nullptr)
      continue;  // CLI11 reports it as not expected, which describeParseError() words
    if (option->get_items_expected_min() == 0)
      continue;  // a switch such as --json: saying it twice changes nothing
    if (++seen[option] == 2)
      return elideMiddle(singleLine(name), 40) + ": given twice; give each flag once";
    if (equals != std::string::npos)
      continue;
    const std::string shown = elideMiddle(singleLine(name), 40);
    if (i + 1 == args.size())
      return shown + ": missing value (it is the last argument; give " + option->get_type_name() +
             " after it)";
    if (looksLikeFlag(args[i + 1]))
      return shown + ": missing value (the next argument is the flag " +
             elideMiddle(singleLine(args[i + 1]), 40) + ")";
    ++i;  // the value, which may start with '-' (a negative number)
  }
  return std::nullopt;
}

std::string describeExtras(const std::string& command, const std::vector<std::string>& extras,
                           const CLI::App* flagsOf) {
  const std::string& first = extras.front();
  std::string message =
      (command.empty() ? "" : command + ": ") + quoteTyped(first) + " not expected";
  if (looksLikeFlag(first)) {
    message += ": no such flag";
    if (flagsOf != nullptr)
      if (const std::optional<std::string> hint =
              closest(first.substr(0, first.find('=')), longFlags(*flagsOf)))
        message += " (did you mean " + *hint + "?)";
  } else if (command.empty()) {
    message += ": give a command first";
  }
  if (extras.size() > 1)
    message += ", nor " + std::to_string(extras.size() - 1) + " more after it";
  return message + seeHelp(command);
}

}  // namespace

std::optional<std::string> findArgumentMistake(const CLI::App& app,
                                               const std::vector<std::string>& args) {
  if (args.empty() || args.front().empty() || args.front().front() == '-')
    return std::nullopt;  // no command, or a flag of the program such as --help
  const CLI::App* command = findCommand(app, args.front());
  if (command == nullptr) {
    std::vector<std::string> names;
    for (const CLI::App* known : commands(app))
      names.push_back(known->get_name());
    const std::optional<std::string> hint = closest(args.front(), names);
    return "unknown command " + quoteTyped(args.front()) +
           (hint ? " (did you mean " + *hint + "?)" : "") + "; choose " + commandList(app) +
           seeHelp("");
  }
  return findFlagMistake(*command, args);
}

std::string describeParseError(const CLI::App& app, const CLI::ParseError& error) {
  if (dynamic_cast<const CLI::ExtrasError*>(&error) != nullptr) {
    // CLI11 lists the extras in the order of its reversed argument vector; remaining() keeps
    // the order typed.
    for (const CLI::App* command : commands(app))
      if (command->parsed() && !command->remaining().empty())
        return describeExtras(command->get_name(), command->remaining(), command);
    if (!app.remaining().empty())
      return describeExtras("", app.remaining(), nullptr);
  }
  return singleLine(error.what()) + seeHelp("");
}

}  // namespace redlab::cli
