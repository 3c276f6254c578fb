#include "redlab/text/printable_text.h"

#include <cstdio>

namespace redlab {
namespace {

unsigned char byteOf(char c) {
  return static_cast<unsigned char>(c);
}

// The length of the sequence a lead byte starts (0: the byte cannot start one) and the range
// its second byte must lie in (Unicode Table 3-7, "Well-Formed UTF-8 Byte Sequences"); every
// later byte lies in 80..BF.
struct LeadByte {
  int size{0};
  unsigned char secondLow{0x80};
  unsigned char secondHigh{0xBF};
};

LeadByte leadByte(unsigned char byte) {
  if (byte < 0x80)
    return {1};
  if (byte >= 0xC2 && byte <= 0xDF)
    return {2};
  if (byte == 0xE0)
    return {3, 0xA0, 0xBF};  // below A0 would be an overlong form
  if (byte == 0xED)
    return {3, 0x80, 0x9F};  // A0 and above would be a UTF-16 surrogate
  if (byte >= 0xE1 && byte <= 0xEF)
    return {3};
  if (byte == 0xF0)
    return {4, 0x90, 0xBF};  // below 90 would be an overlong form
  if (byte >= 0xF1 && byte <= 0xF3)
    return {4};
  if (byte == 0xF4)
    return {4, 0x80, 0x8F};  // 90 and above would pass U+10FFFF
  return {};                 // 80..C1 (continuations, overlong leads) and F5..FF
}

bool isControl(std::string_view character) {
  if (character.size() == 1)
    return byteOf(character[0]) < 0x20 || byteOf(character[0]) == 0x7F;
  // U+0080..U+009F: the C1 controls, among them CSI (U+009B), which some terminals obey.
  return character.size() == 2 && byteOf(character[0]) == 0xC2 && byteOf(character[1]) <= 0x9F;
}

void appendEscaped(std::string_view character, std::string& out) {
  for (const char c : character) {
    char escaped[8];
    std::snprintf(escaped, sizeof escaped, "\\x%02x", byteOf(c));
    out += escaped;
  }
}

}  // namespace

void PrintableText::emitCharacter(std::string_view character, std::string& out) const {
  if (controls_ == ControlCharacters::Kept || !isControl(character)) {
    out += character;
    return;
  }
  const char c = character[0];
  if (controls_ == ControlCharacters::LineBreaksAsSpaces && (c == '\n' || c == '\r'))
    out += ' ';
  else if (controls_ == ControlCharacters::LineFeedsKept && (c == '\n' || c == '\t'))
    out += c;
  else
    appendEscaped(character, out);
}

void PrintableText::append(std::string_view bytes, std::string& out) {
  out.reserve(out.size() + bytes.size());
  for (std::size_t i = 0; i < bytes.size();) {
    const unsigned char byte = byteOf(bytes[i]);
    if (pendingSize_ == 0) {
      const LeadByte lead = leadByte(byte);
      if (lead.size == 0) {
        out += kReplacementCharacter;
      } else if (lead.size == 1) {
        emitCharacter(bytes.substr(i, 1), out);
      } else {
        pending_[0] = bytes[i];
        pendingSize_ = 1;
        expectedSize_ = lead.size;
      }
      ++i;
      continue;
    }
    const LeadByte lead = leadByte(byteOf(pending_[0]));
    const bool second = pendingSize_ == 1;
    const unsigned char low = second ? lead.secondLow : 0x80;
    const unsigned char high = second ? lead.secondHigh : 0xBF;
    if (byte < low || byte > high) {
      // The sequence broke off: each byte of it is bad, and this byte starts afresh.
      for (int k = 0; k < pendingSize_; ++k)
        out += kReplacementCharacter;
      pendingSize_ = 0;
      continue;
    }
    pending_[pendingSize_++] = bytes[i++];
    if (pendingSize_ == expectedSize_) {
      emitCharacter(std::string_view(pending_, static_cast<std::size_t>(pendingSize_)), out);
      pendingSize_ = 0;
    }
  }
}

void PrintableText::finish(std::string& out) {
  for (int k = 0; k < pendingSize_; ++k)
    out += kReplacementCharacter;
  pendingSize_ = 0;
}

std::string printableText(std::string_view text, ControlCharacters controls) {
  PrintableText printable(controls);
  std::string out;
  printable.append(text, out);
  printable.finish(out);
  return out;
}

bool isValidUtf8(std::string_view text) {
  // Kept controls and no replacement needed: the text comes back unchanged exactly when valid.
  return printableText(text, ControlCharacters::Kept) == text;
}

}  // namespace redlab
