#include "cli/run_progress.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "cli/cli_app.h"
#include "cli/message_text.h"

namespace redlab::cli {
namespace {

// A file name in the estimate is shortened to this, so the line stays one line.
constexpr std::size_t kNameShown = 80;

double secondsBetween(RunProgress::Clock::time_point from, RunProgress::Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

}  // namespace

std::string formatDuration(double seconds) {
  const long long whole = std::max(1LL, std::llround(seconds));
  char text[48];
  if (whole < 60)
    std::snprintf(text, sizeof text, "%lld s", whole);
  else if (whole < 3600)
    std::snprintf(text, sizeof text, "%lld min %02lld s", whole / 60, whole % 60);
  else
    std::snprintf(text, sizeof text, "%lld h %02lld min", whole / 3600, (whole % 3600) / 60);
  return text;
}

std::string formatByteSize(std::uintmax_t bytes) {
  static const char* const kUnits[] = {"kB", "MB", "GB", "TB", "PB"};
  if (bytes < 1000)
    return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
  double value = static_cast<double>(bytes) / 1000.0;
  std::size_t unit = 0;
  while (value >= 999.5 && unit + 1 < sizeof kUnits / sizeof *kUnits) {
    value /= 1000.0;
    ++unit;
  }
  // Three significant figures: 4.24 MB, 12.1 GB, 212 MB.
  char text[48];
  const int decimals = value >= 99.95 ? 0 : value >= 9.995 ? 1 : 2;
  std::snprintf(text, sizeof text, "%.*f %s", decimals, value, kUnits[unit]);
  return text;
}

RunProgress::RunProgress(long long totalSteps, std::optional<std::uintmax_t> csvBytes,
                         std::string csvName, const RunProgressSettings& settings,
                         std::function<Clock::time_point()> now, std::ostream& err)
    : total_(totalSteps),
      csvBytes_(csvBytes),
      csvName_(std::move(csvName)),
      settings_(settings),
      now_(now ? std::move(now) : std::function<Clock::time_point()>(&Clock::now)),
      err_(err) {
  start_ = now_();
  lastDrawn_ = start_;
}

void RunProgress::step() {
  ++done_;
  // Once the projection is made, only a progress line needs the clock.
  if (projected_ && !(announced_ && settings_.terminal))
    return;
  const Clock::time_point now = now_();
  if (projected_) {
    if (now - lastDrawn_ >= settings_.redrawEvery)
      drawLine(now);
    return;
  }
  const double elapsed = secondsBetween(start_, now);
  if (now - start_ < settings_.estimateAfter || elapsed <= 0.0)
    return;
  projected_ = true;
  const double rate = static_cast<double>(done_) / elapsed;
  const double projected = static_cast<double>(total_) / rate;
  if (projected * 1000.0 <= static_cast<double>(settings_.announceAbove.count()))
    return;
  announced_ = true;
  err_ << kProgram << ": this run will take about " << formatDuration(projected) << " (" << total_
       << " steps at " << std::llround(rate) << " steps/s)";
  if (csvBytes_)
    err_ << " and write about " << formatByteSize(*csvBytes_) << " of CSV to "
         << elideMiddle(csvName_, kNameShown);
  err_ << "; Ctrl+C stops it cleanly" << std::endl;
  if (settings_.terminal)
    drawLine(now);
}

void RunProgress::drawLine(Clock::time_point now) {
  lastDrawn_ = now;
  const double elapsed = secondsBetween(start_, now);
  const double rate = elapsed > 0.0 ? static_cast<double>(done_) / elapsed : 0.0;
  const long long left = total_ > done_ ? total_ - done_ : 0;
  char text[160];
  std::snprintf(text, sizeof text, "%3lld%% of %lld steps, %lld steps/s, %s left",
                total_ > 0 ? done_ * 100 / total_ : 100LL, total_, std::llround(rate),
                rate > 0.0 ? formatDuration(static_cast<double>(left) / rate).c_str() : "?");
  // '\r' returns to the line's start; ESC [K erases what a longer line left behind.
  err_ << '\r' << text << "\x1b[K" << std::flush;
  lineShown_ = true;
}

void RunProgress::finish() {
  if (!lineShown_)
    return;
  err_ << "\r\x1b[K" << std::flush;
  lineShown_ = false;
}

}  // namespace redlab::cli
