#pragma once
/// \file
/// The count flags of the command line (--steps), read by the core's rule for whole numbers
/// (redlab/text/number_parsing.h) and checked against the flag's range.

#include <string>

#include "redlab/text/number_parsing.h"

namespace redlab::cli {

/// parseWholeNumber() for the value of `flag`, which must lie in lower..upper. Throws
/// InputError naming the flag and quoting the text as typed (an empty text as "an empty
/// value"), e.g. "--steps: must be a whole number from 1 to 10000000, got '0x10'".
long long parseWholeNumberFlag(const std::string& flag, const std::string& text, long long lower,
                               long long upper);

}  // namespace redlab::cli
