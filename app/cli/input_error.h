#pragma once
/// \file
/// The one exception the command-line layer throws for bad input.

#include <stdexcept>
#include <string>

namespace redlab::cli {

/// A problem with one command-line flag. what() reads "--flag: problem", a single line, so
/// the user sees at once which flag to fix.
class InputError : public std::runtime_error {
 public:
  InputError(const std::string& flag, const std::string& problem)
      : std::runtime_error(flag + ": " + problem), flag_(flag) {}

  const std::string& flag() const { return flag_; }

 private:
  std::string flag_;
};

}  // namespace redlab::cli
