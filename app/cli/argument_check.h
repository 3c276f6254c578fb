#pragma once
/// \file
/// The argument mistakes CLI11 reports badly, found before it parses and worded for the user:
/// a misspelt command ("did you mean rates?"), a flag directly followed by another flag (CLI11
/// takes "--q --xdot 0.5,0" as --q = "--xdot" and then blames 0.5,0), a flag given twice; and
/// CLI11's own errors rewritten so that the arguments they quote read in the order typed.

#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class ParseError;
}  // namespace CLI

namespace redlab::cli {

/// The problem with `args` (the arguments after the program name) as one line, or nothing when
/// CLI11 may parse them. `app` is the fully built command line; it is only read.
std::optional<std::string> findArgumentMistake(const CLI::App& app,
                                               const std::vector<std::string>& args);

/// A CLI11 parse error as one line for the user. "Not expected" arguments are listed in the
/// order typed, with a "did you mean" for a misspelt flag; other CLI11 texts are kept.
std::string describeParseError(const CLI::App& app, const CLI::ParseError& error);

}  // namespace redlab::cli
