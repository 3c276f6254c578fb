#pragma once
/// \file
/// What redundancy-cli writes to standard output, made printable on the way (printable_text.h):
/// a scenario's title, a path or a lesson's text may hold bytes that are not UTF-8 or control
/// characters (ESC, BEL), and neither may reach the user's terminal as they are.

#include <ostream>
#include <streambuf>
#include <string>

#include "redlab/text/printable_text.h"

namespace redlab::cli {

/// A stream buffer that passes every byte written to it through PrintableText (line feeds and
/// tabs kept, other control characters as \xHH, each stray byte as U+FFFD) to `target`, as it
/// arrives, so that output still streams. Destroying it ends the text (finish()).
class PrintableStreamBuffer : public std::streambuf {
 public:
  explicit PrintableStreamBuffer(std::ostream& target);
  ~PrintableStreamBuffer() override;
  PrintableStreamBuffer(const PrintableStreamBuffer&) = delete;
  PrintableStreamBuffer& operator=(const PrintableStreamBuffer&) = delete;

 protected:
  int_type overflow(int_type c) override;
  std::streamsize xsputn(const char* bytes, std::streamsize count) override;
  int sync() override;

 private:
  void forward(const std::string& text);

  std::ostream& target_;
  PrintableText printable_{ControlCharacters::LineFeedsKept};
  std::string converted_{};
};

/// An output stream over a PrintableStreamBuffer: what the commands write to instead of the
/// caller's standard output.
class PrintableOutput {
 public:
  explicit PrintableOutput(std::ostream& target) : buffer_(target), stream_(&buffer_) {}
  std::ostream& stream() { return stream_; }

 private:
  PrintableStreamBuffer buffer_;
  std::ostream stream_;
};

}  // namespace redlab::cli
