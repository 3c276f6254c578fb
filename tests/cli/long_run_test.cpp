// Long runs: the estimate printed once after the first second of a long run, the progress line
// on a terminal only, the free-space refusal before the run, and a clean stop on SIGINT and
// SIGTERM. The thresholds, the clock, the free space and the stop flag are RunContext's, so
// that a "long" run here takes milliseconds: a fake clock that advances 1 ms per reading makes
// a run of N + 1 = 1001 steps last 1 s of its time, whatever the machine.

#include <gtest/gtest.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/input_error.h"
#include "cli/run_command.h"
#include "cli/run_csv_output.h"
#include "cli/run_progress.h"
#include "cli/scenario_argument.h"
#include "cli_process.h"
#include "cli_runner.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

namespace fs = std::filesystem;
using std::chrono::milliseconds;

constexpr const char* kPreviousCsv = "the previous CSV\n";

std::string fileText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), {});
}

std::size_t occurrences(const std::string& text, const std::string& part) {
  std::size_t count = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1))
    ++count;
  return count;
}

bool hasPartialFile(const TempDirectory& directory) {
  for (const fs::directory_entry& entry : fs::directory_iterator(directory.path()))
    if (entry.path().filename().string().find(".partial-") != std::string::npos)
      return true;
  return false;
}

// A clock that moves 1 ms each time it is read, and may act at a given reading.
struct SteppingClock {
  RunProgress::Clock::time_point time{};
  int readings{0};
  int actAt{-1};
  volatile std::sig_atomic_t* stop{nullptr};

  RunProgress::Clock::time_point read() {
    if (++readings == actAt && stop)
      *stop = SIGINT;
    time += milliseconds(1);
    return time;
  }
};

struct CommandRun {
  int exitCode{-1};
  std::string out;
  std::string err;
};

CommandRun runWith(const RunOptions& options, const RunContext& context) {
  std::ostringstream out;
  std::ostringstream err;
  CommandRun run;
  run.exitCode = runRunCommand(options, out, err, context);
  run.out = out.str();
  run.err = err.str();
  return run;
}

RunContext quickContext(SteppingClock& clock, bool terminal) {
  RunContext context;
  context.progress.estimateAfter = milliseconds(50);
  context.progress.announceAbove = milliseconds(100);
  context.progress.redrawEvery = milliseconds(250);
  context.progress.terminal = terminal;
  context.now = [&clock] { return clock.read(); };
  return context;
}

RunOptions example26(const std::string& csv) {
  RunOptions options;
  options.scenario = "example-2.6";  // N = 1000
  options.csv = csv;
  return options;
}

TEST(LongRun, ALongRunIsAnnouncedOnceWithItsTimeAndCsvSize) {
  const TempDirectory directory;
  SteppingClock clock;
  const CommandRun run =
      runWith(example26(directory.file("run.csv")), quickContext(clock, /*terminal=*/false));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(occurrences(run.err, "this run will take about"), 1u) << run.err;
  EXPECT_NE(run.err.find("about 1 s (1001 steps at 1000 steps/s)"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("of CSV to " + directory.file("run.csv")), std::string::npos);
  EXPECT_NE(run.err.find("kB"), std::string::npos) << run.err;  // some 210 kB
  // Not a terminal: nothing more, and no carriage return.
  EXPECT_EQ(lineCount(run.err), 1);
  EXPECT_EQ(run.err.find('\r'), std::string::npos);
  EXPECT_NE(run.out.find("Reached:         yes"), std::string::npos);
}

TEST(LongRun, ARunProjectedUnderTheThresholdSaysNothing) {
  const TempDirectory directory;
  SteppingClock clock;
  RunContext context = quickContext(clock, /*terminal=*/true);
  context.progress.announceAbove = milliseconds(1500);  // the run's 1 s stays under it
  const CommandRun run = runWith(example26(directory.file("run.csv")), context);
  ASSERT_EQ(run.exitCode, 0);
  EXPECT_TRUE(run.err.empty()) << run.err;
}

TEST(LongRun, OnATerminalAProgressLineIsRedrawnAFewTimesASecondAndCleared) {
  const TempDirectory directory;
  SteppingClock clock;
  const CommandRun run =
      runWith(example26(directory.file("run.csv")), quickContext(clock, /*terminal=*/true));
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(occurrences(run.err, "this run will take about"), 1u);
  // Each redraw starts with '\r' and says percent, rate and time left.
  const std::size_t redraws = occurrences(run.err, "% of 1001 steps, ");
  EXPECT_GE(redraws, 2u) << run.err;
  // At most one per 250 ms of the run's 1 s, plus the first.
  EXPECT_LE(redraws, 1001 / 250 + 1u) << run.err;
  EXPECT_EQ(occurrences(run.err, " steps/s, "), redraws);
  EXPECT_EQ(occurrences(run.err, " left"), redraws);
  // Percentages grow.
  std::vector<int> percents;
  for (std::size_t at = run.err.find('\r'); at != std::string::npos;
       at = run.err.find('\r', at + 1))
    if (std::isdigit(static_cast<unsigned char>(run.err[at + 3])))
      percents.push_back(std::atoi(run.err.c_str() + at + 1));
  EXPECT_TRUE(std::is_sorted(percents.begin(), percents.end()));
  // The line is cleared at the end, so the shell's prompt starts at the margin.
  EXPECT_EQ(run.err.substr(run.err.size() - 4), "\r\x1b[K");
}

TEST(LongRun, AStopRequestEndsTheRunWithTheReportSoFarAndTheOldCsvKept) {
  const TempDirectory directory;
  const std::string csv = directory.write("run.csv", kPreviousCsv);
  volatile std::sig_atomic_t stop = 0;
  SteppingClock clock;
  clock.actAt = 30;  // before the projection at 50 ms, after which a quiet run reads no clock
  clock.stop = &stop;
  RunContext context = quickContext(clock, false);
  context.stopSignal = &stop;
  RunOptions options = example26(csv);
  const CommandRun text = runWith(options, context);
  EXPECT_EQ(text.exitCode, 130);
  const std::size_t at = text.out.find("Reached:         no: stopped at step ");
  ASSERT_NE(at, std::string::npos) << text.out;
  const int step = std::atoi(text.out.c_str() + at + 37);
  EXPECT_GT(step, 1);
  EXPECT_LT(step, 1001);
  EXPECT_NE(text.out.find("Steps:           " + std::to_string(step) + " recorded"),
            std::string::npos);
  EXPECT_NE(text.err.find("stopped at step " + std::to_string(step) + " by the user (SIGINT); '" +
                          csv + "' was not written"),
            std::string::npos)
      << text.err;
  EXPECT_EQ(fileText(csv), kPreviousCsv);
  EXPECT_FALSE(hasPartialFile(directory));

  stop = 0;
  clock = SteppingClock{};
  clock.actAt = 30;  // before the projection at 50 ms, after which a quiet run reads no clock
  clock.stop = &stop;
  options.json = true;
  const CommandRun json = runWith(options, context);
  EXPECT_EQ(json.exitCode, 130);
  const nlohmann::json report = nlohmann::json::parse(json.out);
  EXPECT_EQ(report["message"].get<std::string>(),
            "stopped at step " + std::to_string(report["steps"].get<int>()) + " by the user");
  EXPECT_FALSE(report["reached"].get<bool>());
  EXPECT_EQ(fileText(csv), kPreviousCsv);
}

TEST(LongRun, AStoppedCompareFileListsTheVariantsItDidNotRun) {
  volatile std::sig_atomic_t stop = 0;
  SteppingClock clock;
  clock.actAt = 30;
  clock.stop = &stop;
  RunContext context = quickContext(clock, false);
  context.stopSignal = &stop;
  RunOptions options;
  options.scenario = "compare-pinv-dls";
  options.json = true;
  const CommandRun run = runWith(options, context);
  EXPECT_EQ(run.exitCode, 130);
  const nlohmann::json reports = nlohmann::json::parse(run.out);
  ASSERT_TRUE(reports.is_array());  // the shape of a compare file's report, stopped or not
  ASSERT_GE(reports.size(), 2u);
  EXPECT_NE(reports[0]["message"].get<std::string>().find("by the user"), std::string::npos);
  for (std::size_t i = 1; i < reports.size(); ++i)
    EXPECT_EQ(reports[i]["refused"].get<std::string>().rfind("not run", 0), 0u) << reports[i];
}

// The projection comes from the CSV writer's own row; it is an estimate, so it is held to what
// real runs write: within 10 % for arms with and without obstacles, paths and sns's columns.
TEST(LongRun, TheProjectedCsvSizeIsCloseToWhatRunsWrite) {
  const TempDirectory directory;
  for (const char* name : {"example-2.6", "example-2.9", "compare-sns-dls", "draw-a-path"}) {
    const std::string csv = directory.file(std::string(name) + ".csv");
    const CliRun run = runCliArgs({"run", name, "--steps", "600", "--csv", csv});
    ASSERT_EQ(run.exitCode, 0) << run.err;
    Scenario scenario = loadScenarioArgument(name);
    scenario.plan.intervals = 600;
    const double projected = static_cast<double>(projectedRunCsvBytes(scenario));
    const double written = static_cast<double>(fs::file_size(csv));
    EXPECT_NEAR(projected / written, 1.0, 0.10) << name << ": " << projected << " " << written;
  }
}

TEST(LongRun, ACsvLargerThanTheFreeSpaceIsRefusedBeforeTheRunWithBothSizes) {
  const TempDirectory directory;
  const std::string csv = directory.write("run.csv", kPreviousCsv);
  std::string askedFor;
  RunContext context;
  context.freeBytes = [&askedFor](const std::string& where) {
    askedFor = where;
    return std::optional<std::uintmax_t>(150000);
  };
  std::ostringstream out;
  std::ostringstream err;
  std::string message;
  try {
    runRunCommand(example26(csv), out, err, context);
  } catch (const InputError& error) {
    message = error.what();
  }
  ASSERT_EQ(message.rfind("--csv: ", 0), 0u) << message;
  EXPECT_NE(message.find("150000 bytes"), std::string::npos) << message;
  EXPECT_NE(message.find("N + 1 = 1001 rows"), std::string::npos) << message;
  // The projected size it names is what the run would have written, about 212 kB.
  const std::size_t open = message.find(" (");
  ASSERT_NE(open, std::string::npos);
  const double projected = std::atof(message.c_str() + open + 2);
  EXPECT_GT(projected, 150000.0);
  EXPECT_TRUE(out.str().empty());
  EXPECT_EQ(fileText(csv), kPreviousCsv);
  EXPECT_FALSE(hasPartialFile(directory));
  EXPECT_TRUE(fs::equivalent(askedFor, directory.path()));

  // With room, the same run goes; the CSV is then as large as projected, within 10 %.
  context.freeBytes = [](const std::string&) { return std::optional<std::uintmax_t>(1 << 30); };
  EXPECT_EQ(runRunCommand(example26(csv), out, err, context), 0);
  EXPECT_NEAR(static_cast<double>(fs::file_size(csv)) / projected, 1.0, 0.10);
}

TEST(LongRun, DurationsAndSizesReadAsAPersonWritesThem) {
  EXPECT_EQ(formatDuration(0.2), "1 s");
  EXPECT_EQ(formatDuration(45), "45 s");
  EXPECT_EQ(formatDuration(170), "2 min 50 s");
  EXPECT_EQ(formatDuration(28 * 60 + 5), "28 min 05 s");
  EXPECT_EQ(formatDuration(3900), "1 h 05 min");
  EXPECT_EQ(formatByteSize(1), "1 byte");
  EXPECT_EQ(formatByteSize(999), "999 bytes");
  EXPECT_EQ(formatByteSize(212266), "212 kB");
  EXPECT_EQ(formatByteSize(4240000), "4.24 MB");
  EXPECT_EQ(formatByteSize(12100000000ULL), "12.1 GB");
  EXPECT_EQ(formatByteSize(999999), "1.00 MB");
}

// The real binary and a real signal: the report so far, exit 128 + the signal, the old CSV.
void expectCleanStopOn(int signal, const char* name) {
  const TempDirectory directory;
  const std::string csv = directory.write("run.csv", kPreviousCsv);
  CliProcess run({"run", "example-2.6", "--steps", "1000000", "--csv", csv},
                 directory.file("out.txt"), directory.file("err.txt"));
  ASSERT_TRUE(run.started());
  const std::string partial = directory.file(".run.csv.partial-" + std::to_string(run.pid()));
  ASSERT_TRUE(waitFor([&] { return fs::exists(partial) && fs::file_size(partial) > 0; },
                      milliseconds(1500)));
  run.signal(signal);
  EXPECT_EQ(run.wait(), 128 + signal);
  const std::string out = fileText(directory.file("out.txt"));
  const std::string err = fileText(directory.file("err.txt"));
  EXPECT_NE(out.find("Reached:         no: stopped at step "), std::string::npos) << out;
  EXPECT_NE(err.find(std::string("by the user (") + name + ")"), std::string::npos) << err;
  EXPECT_EQ(fileText(csv), kPreviousCsv);
  EXPECT_FALSE(fs::exists(partial));
}

TEST(LongRunProcess, CtrlCStopsCleanlyWithExit130) {
  expectCleanStopOn(SIGINT, "SIGINT");
}

TEST(LongRunProcess, SigtermStopsCleanlyWithExit143) {
  expectCleanStopOn(SIGTERM, "SIGTERM");
}

}  // namespace
}  // namespace redlab::cli::testing
