#pragma once
/// \file
/// A stream buffer over a file descriptor that remembers why a write failed.
///
/// std::ofstream reports a failed write as a bad stream only; the errno that says why ("No
/// space left on device") is gone by the time the caller looks. This buffer keeps the errno
/// of the first failed write(2), so the message can name the cause.

#include <cstdint>
#include <streambuf>
#include <vector>

namespace redlab::cli {

class FdOutputBuffer : public std::streambuf {
 public:
  /// Writes to `fd`, which the caller keeps open for the buffer's life and closes.
  explicit FdOutputBuffer(int fd);
  FdOutputBuffer(const FdOutputBuffer&) = delete;
  FdOutputBuffer& operator=(const FdOutputBuffer&) = delete;

  /// errno of the first failed write, 0 while every write succeeded. After a failure the
  /// buffer takes no more bytes (the stream turns bad).
  int error() const { return error_; }

 protected:
  int_type overflow(int_type ch) override;
  int sync() override;

 private:
  // Hands the buffered bytes to write(2), resuming after a signal or a partial write.
  bool drain();

  int fd_{-1};
  std::vector<char> buffer_;
  int error_{0};
};

}  // namespace redlab::cli
