#include "redlab/text/message_text.h"
#include "redlab/text/printable_text.h"

#include <algorithm>
#include <vector>

namespace redlab {
namespace {

// How much of one typed value a message shows: with the words around it, a message about a
// 5000-digit number stays one short line.
constexpr std::size_t kLongestQuoted = 40;

}  // namespace

std::string elideMiddle(std::string_view text, std::size_t longest) {
  constexpr std::string_view kEllipsis = "...";
  if (text.size() <= longest)
    return std::string(text);
  if (longest <= kEllipsis.size())
    return std::string(text.substr(0, longest));
  const std::size_t kept = longest - kEllipsis.size();
  std::size_t head = (kept + 1) / 2;
  std::size_t tailStart = text.size() - (kept - head);
  // Cut between UTF-8 characters, never inside one, so the message stays valid text.
  const auto continuation = [&](std::size_t i) {
    return (static_cast<unsigned char>(text[i]) & 0xC0) == 0x80;
  };
  while (head > 0 && continuation(head))
    --head;
  while (tailStart < text.size() && continuation(tailStart))
    ++tailStart;
  return std::string(text.substr(0, head)) + std::string(kEllipsis) +
         std::string(text.substr(tailStart));
}

std::string quoteTyped(std::string_view text) {
  if (text.empty())
    return "an empty value";
  return "'" + elideMiddle(printableText(text, ControlCharacters::Escaped), kLongestQuoted) + "'";
}

std::string singleLine(std::string_view text) {
  return printableText(text, ControlCharacters::LineBreaksAsSpaces);
}

std::size_t editDistance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> previous(b.size() + 1), current(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j)
    previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t substitute = previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, substitute});
    }
    std::swap(previous, current);
  }
  return previous[b.size()];
}

}  // namespace redlab
