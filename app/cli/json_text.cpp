#include "cli/json_text.h"

#include <cstdio>
#include <utility>

#include "redlab/text/printable_text.h"

namespace redlab::cli {
namespace {

std::string validText(const std::string& text) {
  return printableText(text, ControlCharacters::Kept);
}

// The document with its strings and keys made valid; numbers, booleans and null as they are.
OrderedJson withValidStrings(const OrderedJson& value) {
  if (value.is_string())
    return validText(value.get_ref<const std::string&>());
  if (value.is_array()) {
    OrderedJson list = OrderedJson::array();
    for (const OrderedJson& item : value)
      list.push_back(withValidStrings(item));
    return list;
  }
  if (value.is_object()) {
    OrderedJson object = OrderedJson::object();
    for (const auto& [key, item] : value.items())
      object[validText(key)] = withValidStrings(item);
    return object;
  }
  return value;
}

// The writer escapes C0 only; DEL and the C1 range (U+0080-U+009F, among them CSI) it writes
// raw, and a terminal may act on them. They can only stand inside strings, where \u00XX is
// the same character to a JSON reader.
std::string escapeDelAndC1(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char byte = static_cast<unsigned char>(text[i]);
    const bool c1 =
        byte == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F;
    if (byte != 0x7F && !c1) {
      out += text[i];
      continue;
    }
    const unsigned code = c1 ? static_cast<unsigned char>(text[++i]) : byte;
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\u%04x", code);
    out += escaped;
  }
  return out;
}

}  // namespace

std::string jsonText(const OrderedJson& document) {
  return escapeDelAndC1(withValidStrings(document).dump(2)) + '\n';
}

}  // namespace redlab::cli
