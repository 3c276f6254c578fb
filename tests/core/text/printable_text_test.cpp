// Text from outside made printable (printable_text.h): each byte that is not part of
// well-formed UTF-8 becomes one U+FFFD, control characters become \xHH by the caller's rule,
// and a character split between two pieces of a stream survives.

#include <gtest/gtest.h>

#include <string>
#include <string_view>

#include "redlab/text/message_text.h"
#include "redlab/text/printable_text.h"

namespace redlab {
namespace {

std::size_t replacements(const std::string& text) {
  std::size_t count = 0;
  for (std::size_t at = text.find(kReplacementCharacter); at != std::string::npos;
       at = text.find(kReplacementCharacter, at + 1))
    ++count;
  return count;
}

bool hasRawControl(const std::string& text, bool lineFeedsAllowed) {
  for (std::size_t i = 0; i < text.size(); ++i) {
    const unsigned char byte = static_cast<unsigned char>(text[i]);
    if (lineFeedsAllowed && (byte == '\n' || byte == '\t'))
      continue;
    if (byte < 0x20 || byte == 0x7f)
      return true;
    if (byte == 0xC2 && i + 1 < text.size() && static_cast<unsigned char>(text[i + 1]) <= 0x9F)
      return true;
  }
  return false;
}

TEST(PrintableText, WellFormedUtf8PassesUnchanged) {
  // ASCII, the middle dot and Greek of K_p·Δt, ≥, a CJK character and an emoji (4 bytes).
  const std::string text = "K_p\u00b7\u0394t \u2265 2, \u5b57 \U0001F600 end";
  EXPECT_TRUE(isValidUtf8(text));
  for (ControlCharacters rule : {ControlCharacters::Escaped, ControlCharacters::LineBreaksAsSpaces,
                                 ControlCharacters::LineFeedsKept, ControlCharacters::Kept})
    EXPECT_EQ(printableText(text, rule), text);
}

TEST(PrintableText, EachStrayByteBecomesOneReplacementCharacter) {
  struct Case {
    std::string bytes;
    std::size_t bad;
  };
  const Case cases[] = {
      {"a\xff"
       "b",
       1},              // never a UTF-8 byte
      {"\xfe\xff", 2},  // two of them
      {"\x80"
       "abc",
       1},          // a continuation byte without a lead
      {"\xc3", 1},  // a lead byte cut off at the end
      {"\xe2\x82"
       "x",
       2},                      // a three-byte sequence broken after two
      {"\xc0\xaf", 2},          // an overlong '/', forbidden by Table 3-7
      {"\xe0\x80\xaf", 3},      // overlong again, in three bytes
      {"\xed\xa0\x80", 3},      // a UTF-16 surrogate, not a character
      {"\xf4\x90\x80\x80", 4},  // past U+10FFFF
      {"\xf5\x80", 2},          // a lead byte no sequence may start with
      {"ok \xc3\xa9 \xa9", 1},  // é is fine, the lone A9 after it is not
  };
  for (const Case& c : cases) {
    const std::string printed = printableText(c.bytes, ControlCharacters::Kept);
    EXPECT_TRUE(isValidUtf8(printed)) << c.bytes;
    EXPECT_EQ(replacements(printed), c.bad) << c.bytes;
    EXPECT_FALSE(isValidUtf8(c.bytes)) << c.bytes;
  }
  // The good bytes around the bad ones are kept in order.
  EXPECT_EQ(printableText("a\xff"
                          "b",
                          ControlCharacters::Kept),
            "a\xEF\xBF\xBD"
            "b");
  EXPECT_EQ(printableText("\xe2\x82"
                          "x",
                          ControlCharacters::Kept),
            "\xEF\xBF\xBD\xEF\xBF\xBD"
            "x");
}

TEST(PrintableText, ControlCharactersFollowTheCallersRule) {
  // ESC ] 0 ; BEL retitles an xterm; ESC [ 2 J clears it; CR lets a line hide its start.
  const std::string hostile = "Safe\x1b]0;pwned\x07 line\r\nnext\tcol\x7f";
  EXPECT_EQ(printableText(hostile, ControlCharacters::Escaped),
            "Safe\\x1b]0;pwned\\x07 line\\x0d\\x0anext\\x09col\\x7f");
  EXPECT_EQ(printableText(hostile, ControlCharacters::LineBreaksAsSpaces),
            "Safe\\x1b]0;pwned\\x07 line  next\\x09col\\x7f");
  EXPECT_EQ(printableText(hostile, ControlCharacters::LineFeedsKept),
            "Safe\\x1b]0;pwned\\x07 line\\x0d\nnext\tcol\\x7f");
  EXPECT_EQ(printableText(hostile, ControlCharacters::Kept), hostile);
  for (ControlCharacters rule : {ControlCharacters::Escaped, ControlCharacters::LineBreaksAsSpaces,
                                 ControlCharacters::LineFeedsKept})
    EXPECT_FALSE(
        hasRawControl(printableText(hostile, rule), rule == ControlCharacters::LineFeedsKept));
}

TEST(PrintableText, TheC1ControlsAreEscapedToo) {
  // U+009B is CSI in one character, which some terminals obey like ESC [.
  const std::string csi =
      "a\xc2\x9b"
      "2J b\xc2\xa0"
      "c";  // U+00A0 (no-break space) is text
  EXPECT_EQ(printableText(csi, ControlCharacters::LineFeedsKept),
            "a\\xc2\\x9b2J b\xc2\xa0"
            "c");
}

TEST(PrintableText, ACharacterSplitBetweenPiecesSurvives) {
  const std::string whole = "x \u2265 \U0001F600 \xff y";
  for (std::size_t cut = 0; cut <= whole.size(); ++cut) {
    PrintableText stream(ControlCharacters::LineFeedsKept);
    std::string out;
    stream.append(std::string_view(whole).substr(0, cut), out);
    stream.append(std::string_view(whole).substr(cut), out);
    stream.finish(out);
    EXPECT_EQ(out, printableText(whole, ControlCharacters::LineFeedsKept)) << "cut at " << cut;
    EXPECT_EQ(replacements(out), 1u);
  }
  // A sequence still open when the text ends is bad, byte by byte.
  PrintableText open(ControlCharacters::Kept);
  std::string out;
  open.append("\xf0\x9f\x98", out);
  EXPECT_EQ(out, "") << "waits for the next piece";
  open.finish(out);
  EXPECT_EQ(replacements(out), 3u);
}

TEST(PrintableText, MessagesUseTheSameRule) {
  EXPECT_EQ(quoteTyped("dls\x1b[2J"), "'dls\\x1b[2J'");
  EXPECT_EQ(replacements(quoteTyped("\xff\xfe")), 2u);
  EXPECT_EQ(singleLine("a\nb\x07\xff"), "a b\\x07\xEF\xBF\xBD");
  // Shortening keeps whole characters, so the elided message is still valid UTF-8.
  EXPECT_TRUE(isValidUtf8(quoteTyped(std::string(100, '\xff'))));
}

}  // namespace
}  // namespace redlab
