#pragma once
/// \file
/// The flags of `rates` that set a method parameter. Each is named by its parameter's key in
/// the method catalogue (MethodParameter::key, method_description.h), which says which methods
/// read it, its bound, size and default; this table adds only what the command line shows: the
/// value's type name, the words a refusal uses and the help line, in the order `rates --help`
/// lists them. parameter_flags_test.cpp checks that the table and the catalogue agree.

#include <string>
#include <vector>

namespace redlab::cli {

/// One parameter flag of `rates`.
struct ParameterFlag {
  const char* key;       ///< MethodParameter::key, the flag without "--".
  const char* typeName;  ///< NUMBER or LIST, as the help shows it.
  const char* noun;      ///< What a refusal calls it: "does not use a damping factor".
  /// Listed after --extra and --zdot in the help (v, which belongs with the null space).
  bool afterTaskFlags{false};
};

/// The parameter flags, in the order `rates --help` lists them and buildRatesRequest() checks
/// them.
const std::vector<ParameterFlag>& parameterFlags();

/// The help line of a parameter flag, with the methods that read it and the catalogue's
/// defaults. Throws std::invalid_argument for a key that is not in parameterFlags().
std::string parameterFlagHelp(const std::string& key);

/// "dls, nullspace": the keys of the methods that read the parameter `key`, in catalogue order.
std::string methodsReading(const std::string& key);

}  // namespace redlab::cli
