#pragma once
/// \file
/// What a long `run` says while it goes: once, after its first second, how long it will take
/// and how much CSV it will write, when that is long (N = 10^6 takes minutes, N = 10^7 half an
/// hour and 12 GB); and, on a terminal, a progress line.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <ostream>
#include <string>

namespace redlab::cli {

/// When and how RunProgress speaks. The defaults are the CLI's; tests give short ones (and a
/// clock of their own) so that a "long" run takes milliseconds.
struct RunProgressSettings {
  /// How long the run goes before its total is projected from the steps done so far.
  std::chrono::milliseconds estimateAfter{1000};
  /// A run projected to take longer than this is announced on stderr, once.
  std::chrono::milliseconds announceAbove{10000};
  /// The progress line of an announced run is redrawn at most this often.
  std::chrono::milliseconds redrawEvery{250};
  /// stderr is a terminal (isatty): draw the progress line, updated in place with '\r'.
  bool terminal{false};
};

/// Counts a run's steps against its total and speaks on `err` as RunProgressSettings says.
class RunProgress {
 public:
  using Clock = std::chrono::steady_clock;

  /// `totalSteps`: the recorded instants of every run of the command (the scene's and its
  /// variants'); `csvBytes`: the projected CSV, when one is written, to `csvName`. `now` is the
  /// clock (Clock::now when empty).
  RunProgress(long long totalSteps, std::optional<std::uintmax_t> csvBytes, std::string csvName,
              const RunProgressSettings& settings, std::function<Clock::time_point()> now,
              std::ostream& err);

  /// One more recorded instant.
  void step();
  /// Clears the progress line, so that what follows starts at the left margin.
  void finish();
  /// True once the estimate was printed.
  bool announced() const { return announced_; }

 private:
  void drawLine(Clock::time_point now);

  long long total_{0};
  long long done_{0};
  std::optional<std::uintmax_t> csvBytes_;
  std::string csvName_;
  RunProgressSettings settings_;
  std::function<Clock::time_point()> now_;
  std::ostream& err_;
  Clock::time_point start_;
  Clock::time_point lastDrawn_;
  bool projected_{false};
  bool announced_{false};
  bool lineShown_{false};
};

/// "45 s", "2 min 50 s", "1 h 05 min": a duration as a person reads an estimate.
std::string formatDuration(double seconds);

/// "850 kB", "212 MB", "12.1 GB" (decimal units, as disk sizes are sold and df -H prints).
std::string formatByteSize(std::uintmax_t bytes);

}  // namespace redlab::cli
