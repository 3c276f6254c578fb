#pragma once
/// \file
/// An output file of the CLI (`run --csv FILE`), written so that it is never seen half-done.
///
/// A regular file (or a path where nothing is yet) is written to a temporary file beside it,
/// `.NAME.partial-PID`, and renamed onto NAME by commit(): until then the old file is untouched,
/// and readers see either it or the whole new one (rename(2) is atomic within a directory).
/// Two runs onto one path each rename a whole file; the last rename wins. A run that fails or
/// is stopped removes its temporary file; one killed outright (kill -9) leaves it under its
/// partial name, which says what it is. Streams stay streams, as Unix tools treat them: `-` and
/// `/dev/stdout` are standard output, and a FIFO, a device (`/dev/null`, `/dev/full`, a
/// terminal) or a descriptor (`/dev/fd/N`) is written directly, with no temporary file.

#include <cstdint>
#include <memory>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>

namespace redlab::cli {

/// An output that could not be written (the disk is full, the device failed): what() names
/// the flag, the file and the cause, e.g. "--csv: writing 'out.csv' failed: No space left on
/// device". The CLI exits kExitWriteFailed on it, unlike the bad input of InputError: the command
/// line was right.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// True when both paths exist and are one file (same device and inode, after symbolic links),
/// e.g. `out.csv` and `./data/../out.csv`, or a hard link of it.
bool isSameFile(const std::string& a, const std::string& b);

class OutputFile {
 public:
  /// Opens `path` for `flag` (which messages name). "-" and "/dev/stdout" write to
  /// `standardOutput`, which must outlive the file. Throws InputError when the path cannot be
  /// written (a missing directory, no permission, a directory), before anything is written.
  /// Opening a FIFO waits for its reader, as any writer of a FIFO does.
  static OutputFile open(const std::string& flag, const std::string& path,
                         std::ostream& standardOutput);

  OutputFile(OutputFile&& other) noexcept;
  OutputFile& operator=(OutputFile&& other) = delete;
  OutputFile(const OutputFile&) = delete;
  /// Discards a file not committed: its temporary file is removed.
  ~OutputFile();

  /// Where to write.
  std::ostream& stream();
  /// True when the bytes go to a temporary file that commit() renames onto the path.
  bool replacesFile() const { return !temporaryPath_.empty(); }
  /// True when bytes go to standard output.
  bool isStandardOutput() const { return standardOutput_ != nullptr; }
  /// The directory of the temporary file (the file system that must hold the output); empty
  /// when the output is a stream.
  const std::string& directory() const { return directory_; }
  /// The temporary file, empty for a stream.
  const std::string& temporaryPath() const { return temporaryPath_; }
  /// True once a write failed; commit() then throws with the cause. Ask right after writing:
  /// for standard output the cause is the errno of that moment.
  bool failed();

  /// Flushes; for a file, also syncs it to disk, closes it and renames it onto the path.
  /// Throws OutputError naming the cause when any of that failed (the old file is then kept and
  /// the temporary file removed).
  void commit();
  /// Gives up the output: a temporary file is removed (the old file stays as it was), a stream
  /// gets what was buffered, so that a reader ends on a whole row.
  void discard();

 private:
  struct Descriptor;
  OutputFile(std::string flag, std::string path);
  [[noreturn]] void fail(const std::string& what, int error);

  std::string flag_;
  std::string path_;           ///< As given, for messages.
  std::string target_;         ///< The file rename() replaces (symbolic links followed).
  std::string temporaryPath_;  ///< Empty for a stream.
  std::string directory_;
  std::ostream* standardOutput_{nullptr};
  std::unique_ptr<Descriptor> descriptor_;
  /// errno when standard output was first seen failed (its stream keeps no cause).
  int standardOutputError_{0};
  bool done_{false};
};

}  // namespace redlab::cli
