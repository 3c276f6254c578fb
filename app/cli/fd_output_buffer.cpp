#include "cli/fd_output_buffer.h"

#include <cerrno>

#include <unistd.h>

namespace redlab::cli {
namespace {

// Large enough that a row of CSV costs no system call of its own.
constexpr std::size_t kBufferBytes = 1 << 16;

}  // namespace

FdOutputBuffer::FdOutputBuffer(int fd) : fd_(fd), buffer_(kBufferBytes) {
  setp(buffer_.data(), buffer_.data() + buffer_.size());
}

FdOutputBuffer::int_type FdOutputBuffer::overflow(int_type ch) {
  if (!drain())
    return traits_type::eof();
  if (traits_type::eq_int_type(ch, traits_type::eof()))
    return traits_type::not_eof(ch);
  *pptr() = traits_type::to_char_type(ch);
  pbump(1);
  return ch;
}

int FdOutputBuffer::sync() {
  return drain() ? 0 : -1;
}

bool FdOutputBuffer::drain() {
  if (error_ != 0)
    return false;
  const char* next = pbase();
  const char* end = pptr();
  while (next < end) {
    const ssize_t written = ::write(fd_, next, static_cast<std::size_t>(end - next));
    if (written < 0) {
      // Ctrl+C interrupts a write to a slow pipe; the run notices the stop at its next step.
      if (errno == EINTR)
        continue;
      error_ = errno;
      return false;
    }
    next += written;
  }
  setp(buffer_.data(), buffer_.data() + buffer_.size());
  return true;
}

}  // namespace redlab::cli
