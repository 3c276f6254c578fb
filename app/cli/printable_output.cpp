#include "cli/printable_output.h"

namespace redlab::cli {

PrintableStreamBuffer::PrintableStreamBuffer(std::ostream& target) : target_(target) {}

PrintableStreamBuffer::~PrintableStreamBuffer() {
  converted_.clear();
  printable_.finish(converted_);
  forward(converted_);
}

PrintableStreamBuffer::int_type PrintableStreamBuffer::overflow(int_type c) {
  if (traits_type::eq_int_type(c, traits_type::eof()))
    return traits_type::not_eof(c);
  const char byte = traits_type::to_char_type(c);
  xsputn(&byte, 1);
  return c;
}

std::streamsize PrintableStreamBuffer::xsputn(const char* bytes, std::streamsize count) {
  converted_.clear();
  printable_.append(std::string_view(bytes, static_cast<std::size_t>(count)), converted_);
  forward(converted_);
  return count;
}

int PrintableStreamBuffer::sync() {
  // A character split between two writes waits in printable_; the rest is already out.
  target_.flush();
  return target_ ? 0 : -1;
}

void PrintableStreamBuffer::forward(const std::string& text) {
  if (!text.empty())
    target_.write(text.data(), static_cast<std::streamsize>(text.size()));
}

}  // namespace redlab::cli
