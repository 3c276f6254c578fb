#include "cli/number_parsing.h"

#include "cli/input_error.h"
#include "cli/message_text.h"

namespace redlab::cli {

long long parseWholeNumberFlag(const std::string& flag, const std::string& text, long long lower,
                               long long upper) {
  const std::string range =
      "a whole number from " + std::to_string(lower) + " to " + std::to_string(upper);
  const NumberParse parse = parseWholeNumber(text);
  if (!parse.value) {
    const bool blank = text.find_first_not_of(" \t\n\v\f\r") == std::string::npos;
    throw InputError(flag, "must be " + range + ", got " + quoteTyped(text) +
                               (blank ? "" : ", which " + parse.problem));
  }
  // Compared as doubles: a value beyond the range of long long must not be converted.
  if (*parse.value < static_cast<double>(lower) || *parse.value > static_cast<double>(upper))
    throw InputError(flag, "must be " + range + ", got " + quoteTyped(text));
  return static_cast<long long>(*parse.value);
}

}  // namespace redlab::cli
