#include "cli/output_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <system_error>
#include <utility>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli/fd_output_buffer.h"
#include "cli/input_error.h"

namespace redlab::cli {
namespace fs = std::filesystem;

namespace {

// Paths that name a descriptor rather than a file: writing them is writing to what the
// descriptor is (a pipe, a terminal, the file the shell redirected it to), never replacing it.
bool isDescriptorPath(const std::string& path) {
  const auto startsWith = [&path](const char* prefix) { return path.rfind(prefix, 0) == 0; };
  return path == "/dev/stderr" || startsWith("/dev/fd/") || startsWith("/proc/self/fd/");
}

int openRetrying(const std::string& path, int flags, mode_t mode = 0) {
  int fd = -1;
  do
    fd = ::open(path.c_str(), flags | O_CLOEXEC, mode);
  while (fd < 0 && errno == EINTR);
  return fd;
}

std::string cannotWrite(const std::string& path, int error) {
  return "cannot write '" + path + "': " + std::strerror(error);
}

}  // namespace

bool isSameFile(const std::string& a, const std::string& b) {
  struct stat first {};
  struct stat second {};
  if (::stat(a.c_str(), &first) != 0 || ::stat(b.c_str(), &second) != 0)
    return false;
  return first.st_dev == second.st_dev && first.st_ino == second.st_ino;
}

struct OutputFile::Descriptor {
  explicit Descriptor(int descriptor) : fd(descriptor), buffer(descriptor), stream(&buffer) {}
  ~Descriptor() {
    if (fd >= 0)
      ::close(fd);
  }
  int fd{-1};
  FdOutputBuffer buffer;
  std::ostream stream;
};

OutputFile::OutputFile(std::string flag, std::string path)
    : flag_(std::move(flag)), path_(std::move(path)) {}

OutputFile::OutputFile(OutputFile&& other) noexcept
    : flag_(std::move(other.flag_)),
      path_(std::move(other.path_)),
      target_(std::move(other.target_)),
      temporaryPath_(std::move(other.temporaryPath_)),
      directory_(std::move(other.directory_)),
      standardOutput_(other.standardOutput_),
      descriptor_(std::move(other.descriptor_)),
      standardOutputError_(other.standardOutputError_),
      done_(other.done_) {
  other.done_ = true;
}

OutputFile::~OutputFile() {
  if (!done_)
    discard();
}

OutputFile OutputFile::open(const std::string& flag, const std::string& path,
                            std::ostream& standardOutput) {
  OutputFile file(flag, path);
  if (path == "-" || path == "/dev/stdout") {
    file.standardOutput_ = &standardOutput;
    return file;
  }
  struct stat existing {};
  const bool exists = ::stat(path.c_str(), &existing) == 0;
  if (exists && S_ISDIR(existing.st_mode))
    throw InputError(flag, cannotWrite(path, EISDIR));
  if (isDescriptorPath(path) || (exists && !S_ISREG(existing.st_mode))) {
    const int fd = openRetrying(path, O_WRONLY);
    if (fd < 0)
      throw InputError(flag, cannotWrite(path, errno));
    file.descriptor_ = std::make_unique<Descriptor>(fd);
    return file;
  }

  // A symbolic link keeps pointing at the file, which is the one replaced. A file that may not
  // be written is refused as writing it in place would be, although its directory would allow
  // the rename.
  file.target_ = path;
  if (exists) {
    std::error_code error;
    const fs::path resolved = fs::canonical(path, error);
    if (!error)
      file.target_ = resolved.string();
    if (::access(file.target_.c_str(), W_OK) != 0)
      throw InputError(flag, cannotWrite(path, errno));
  }
  const fs::path target(file.target_);
  const std::string name = target.filename().string();
  if (name.empty() || name == "." || name == "..")
    throw InputError(flag, cannotWrite(path, EISDIR));
  file.directory_ = target.parent_path().empty() ? "." : target.parent_path().string();
  // The process id tells whose file it is; a second output of one process (or a stale file
  // of a process long gone with the same id) takes the next free suffix.
  const std::string stem = (fs::path(file.directory_) / ("." + name + ".partial-")).string() +
                           std::to_string(::getpid());
  int fd = -1;
  for (int attempt = 0; fd < 0; ++attempt) {
    const std::string candidate = attempt == 0 ? stem : stem + "-" + std::to_string(attempt);
    fd = openRetrying(candidate, O_WRONLY | O_CREAT | O_EXCL, 0666);
    if (fd >= 0)
      file.temporaryPath_ = candidate;
    else if (errno != EEXIST || attempt >= 100)
      throw InputError(flag, cannotWrite(path, errno));
  }
  file.descriptor_ = std::make_unique<Descriptor>(fd);
  // The new file keeps the old one's permissions, as writing in place would.
  if (exists)
    ::fchmod(fd, existing.st_mode & 07777);
  return file;
}

std::ostream& OutputFile::stream() {
  return standardOutput_ ? *standardOutput_ : descriptor_->stream;
}

bool OutputFile::failed() {
  if (standardOutput_) {
    if (!*standardOutput_ && standardOutputError_ == 0)
      standardOutputError_ = errno;
    return !*standardOutput_;
  }
  return descriptor_->buffer.error() != 0 || !descriptor_->stream;
}

void OutputFile::fail(const std::string& what, int error) {
  discard();
  throw OutputError(flag_ + ": " + what + " failed" +
                    (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
}

void OutputFile::commit() {
  if (done_)
    return;
  const std::string writing = "writing '" + path_ + "'";
  if (standardOutput_) {
    // Standard output reports its cause through errno, set by the C library's stdio (which
    // std::cout writes through); a stream that failed earlier kept the errno of then.
    errno = 0;
    standardOutput_->flush();
    if (failed())
      fail("writing standard output", standardOutputError_);
    done_ = true;
    return;
  }
  Descriptor& descriptor = *descriptor_;
  descriptor.stream.flush();
  if (descriptor.buffer.error() != 0 || !descriptor.stream)
    fail(writing, descriptor.buffer.error());
  // On disk before it takes the name, so that a crash cannot leave the name on an empty file;
  // a file system that only finds out now that the disk is full says so here too.
  if (replacesFile() && ::fsync(descriptor.fd) != 0)
    fail(writing, errno);
  const int fd = descriptor.fd;
  descriptor.fd = -1;
  if (::close(fd) != 0)
    fail(writing, errno);
  if (replacesFile() && ::rename(temporaryPath_.c_str(), target_.c_str()) != 0)
    fail("replacing '" + path_ + "'", errno);
  temporaryPath_.clear();
  done_ = true;
}

void OutputFile::discard() {
  done_ = true;
  if (standardOutput_) {
    standardOutput_->flush();
    return;
  }
  if (!descriptor_)
    return;
  if (!replacesFile()) {
    descriptor_->stream.flush();
    return;
  }
  if (descriptor_->fd >= 0) {
    ::close(descriptor_->fd);
    descriptor_->fd = -1;
  }
  ::unlink(temporaryPath_.c_str());
  temporaryPath_.clear();
}

}  // namespace redlab::cli
