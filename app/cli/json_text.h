#pragma once
/// \file
/// The one way redundancy-cli writes a JSON document, so that every command's output is valid
/// JSON whatever bytes its strings hold.

#include <string>

#include "cli/json_numbers.h"

namespace redlab::cli {

/// `document` indented by two spaces with a closing line feed. Every string and key is made
/// valid UTF-8 first (each stray byte as U+FFFD, printable_text.h): a path or a file name need
/// not be UTF-8, and the JSON writer refuses text that is not. Control characters are left to
/// the writer, which escapes them as \u00XX; DEL and the C1 controls, which it would leave raw,
/// are escaped the same way, so the text holds nothing a terminal acts on.
std::string jsonText(const OrderedJson& document);

}  // namespace redlab::cli
