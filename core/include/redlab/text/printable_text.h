#pragma once
/// \file
/// Text from outside the program (a file's title, a path, a typed value) made safe to show,
/// once for every front end: bytes that are not UTF-8 become U+FFFD and control characters
/// become \xHH, so a hostile title can neither break a JSON writer nor move a terminal's cursor,
/// ring its bell or retitle its window (ESC, BEL, the C1 CSI).

#include <string>
#include <string_view>

namespace redlab {

/// What happens to control characters (C0, DEL and the C1 range U+0080-U+009F).
enum class ControlCharacters {
  /// Every one as \xHH (C1 as the \xHH of its two bytes): a typed value quoted in a message.
  Escaped,
  /// Line feed and carriage return as one space each, the others escaped: one message line.
  LineBreaksAsSpaces,
  /// Line feed and tab kept, the others (carriage return too, which can hide what was written
  /// before it) escaped: text of several lines for a terminal.
  LineFeedsKept,
  /// All kept: for a JSON writer, which escapes them itself.
  Kept,
};

/// The replacement character U+FFFD in UTF-8.
inline constexpr std::string_view kReplacementCharacter = "\xEF\xBF\xBD";

/// Sanitises a text that arrives in pieces (a stream), so that a UTF-8 character split
/// between two pieces is still recognised. Each byte that is not part of a well-formed UTF-8
/// sequence (Unicode Table 3-7: no overlong forms, no surrogates, nothing past U+10FFFF) becomes
/// one U+FFFD.
class PrintableText {
 public:
  explicit PrintableText(ControlCharacters controls) : controls_(controls) {}

  /// Appends the printable form of `bytes` to `out`; a sequence left incomplete at the end of
  /// `bytes` waits for the next piece.
  void append(std::string_view bytes, std::string& out);
  /// Ends the text: the bytes of a sequence left incomplete each become U+FFFD.
  void finish(std::string& out);

 private:
  void emitCharacter(std::string_view character, std::string& out) const;

  ControlCharacters controls_;
  char pending_[4]{};
  int pendingSize_{0};
  int expectedSize_{0};
};

/// The whole of `text` through a PrintableText.
std::string printableText(std::string_view text, ControlCharacters controls);

/// True when every byte of `text` is part of a well-formed UTF-8 sequence.
bool isValidUtf8(std::string_view text);

}  // namespace redlab
