// `run --csv FILE` never leaves a half-written file and never destroys what was there: a
// regular file is replaced whole or not at all, streams (standard output, a FIFO, a device)
// are written directly, the scenario itself is refused, and a failed write names its cause.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "cli/scenario_argument.h"
#include "cli_process.h"
#include "cli_runner.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

namespace fs = std::filesystem;

constexpr const char* kOldContent = "old content, not a CSV\n";

std::string readText(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(file), {});
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> result;
  std::istringstream stream(text);
  for (std::string line; std::getline(stream, line);)
    result.push_back(line);
  return result;
}

int fieldCount(const std::string& line) {
  int fields = 1;
  for (char c : line)
    fields += c == ',' ? 1 : 0;
  return fields;
}

// Every file name in the directory, hidden ones (the temporary files) included.
std::vector<std::string> namesIn(const TempDirectory& directory) {
  std::vector<std::string> names;
  for (const fs::directory_entry& entry : fs::directory_iterator(directory.path()))
    names.push_back(entry.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// A CSV of a whole run: a header, then N + 1 rows with as many fields as the header.
void expectWholeCsv(const std::string& text, std::size_t rows) {
  const std::vector<std::string> all = lines(text);
  ASSERT_EQ(all.size(), rows + 1) << text.substr(0, 200);
  EXPECT_EQ(all.front().rfind("t_s,", 0), 0u);
  for (const std::string& line : all)
    EXPECT_EQ(fieldCount(line), fieldCount(all.front())) << line;
  EXPECT_EQ(text.back(), '\n');
}

// Example 2.2 (b)'s singular posture: rowrank fails at step 1, the run exits 3.
constexpr const char* kFailingRun = R"({
  "version": 1, "name": "singular", "arm": "PRR", "initial_posture": [0.25, 1.5707963267948966, 0],
  "target": [0.5, 0.5], "method": {"name": "rowrank"}
})";

TEST(CsvOutputFile, ACompleteRunReplacesTheOldFileWholeAndLeavesNoTemporaryFile) {
  const TempDirectory directory;
  const std::string csv = directory.write("run.csv", kOldContent);
  ::chmod(csv.c_str(), 0640);
  const CliRun run = runCliArgs({"run", "example-2.6", "--csv", csv});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  expectWholeCsv(readText(csv), 1001);
  EXPECT_EQ(namesIn(directory), std::vector<std::string>{"run.csv"});
  // The new file keeps the old one's permissions, as writing in place would.
  struct stat info {};
  ASSERT_EQ(::stat(csv.c_str(), &info), 0);
  EXPECT_EQ(info.st_mode & 0777, 0640u);
}

TEST(CsvOutputFile, ASymbolicLinkStaysALinkAndItsFileIsReplaced) {
  const TempDirectory directory;
  const std::string target = directory.write("target.csv", kOldContent);
  const std::string link = directory.file("link.csv");
  fs::create_symlink(target, link);
  const CliRun run = runCliArgs({"run", "example-2.6", "--csv", link});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_TRUE(fs::is_symlink(link));
  expectWholeCsv(readText(target), 1001);
  EXPECT_EQ(namesIn(directory), (std::vector<std::string>{"link.csv", "target.csv"}));
}

TEST(CsvOutputFile, ARunThatFailsLeavesTheOldFileAsItWas) {
  const TempDirectory directory;
  const std::string scenario = directory.write("singular.json", kFailingRun);
  const std::string csv = directory.write("run.csv", kOldContent);
  const CliRun run = runCliArgs({"run", scenario, "--csv", csv});
  EXPECT_EQ(run.exitCode, 3) << run.err;
  EXPECT_EQ(readText(csv), kOldContent);
  EXPECT_NE(run.err.find("was not written: the run failed"), std::string::npos) << run.err;
  EXPECT_EQ(namesIn(directory), (std::vector<std::string>{"run.csv", "singular.json"}));
}

TEST(CsvOutputFile, WritingOntoTheScenarioBeingRunIsRefused) {
  const TempDirectory directory;
  const std::string original = readText(resolveScenarioPath("example-2.6"));
  const std::string scenario = directory.write("scene.json", original);
  const std::string hardLink = directory.file("same-inode.json");
  fs::create_hard_link(scenario, hardLink);
  for (const std::string& csv : {scenario, hardLink, directory.path() + "/./scene.json"}) {
    const CliRun run = runCliArgs({"run", scenario, "--csv", csv});
    EXPECT_EQ(run.exitCode, 2) << csv;
    EXPECT_EQ(run.err.rfind("redundancy-cli: --csv: ", 0), 0u) << run.err;
    EXPECT_NE(run.err.find("scenario file being run"), std::string::npos) << run.err;
    EXPECT_TRUE(run.out.empty());
    EXPECT_EQ(readText(scenario), original);
  }
  EXPECT_EQ(namesIn(directory), (std::vector<std::string>{"same-inode.json", "scene.json"}));
}

TEST(CsvOutputFile, AFullDeviceNamesTheCauseAndExitsOne) {
  const CliRun run = runCliArgs({"run", "example-2.6", "--csv", "/dev/full"});
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("--csv"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("/dev/full"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("No space left on device"), std::string::npos) << run.err;
  EXPECT_EQ(run.err.find("internal error"), std::string::npos) << run.err;
  EXPECT_EQ(lineCount(run.err), 1) << run.err;
}

TEST(CsvOutputFile, DevNullIsWrittenDirectly) {
  const CliRun run = runCliArgs({"run", "example-2.6", "--csv", "/dev/null"});
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("Reached:"), std::string::npos);
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
}

TEST(CsvOutputFile, AFifoIsWrittenDirectlyWithNoTemporaryFile) {
  const TempDirectory directory;
  const std::string fifo = directory.file("rows.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  std::string received;
  std::vector<std::string> namesWhileOpen;
  std::thread reader([&] {
    std::ifstream stream(fifo, std::ios::binary);  // opens once the writer has
    namesWhileOpen = namesIn(directory);
    received.assign(std::istreambuf_iterator<char>(stream), {});
  });
  const CliRun run = runCliArgs({"run", "example-2.6", "--csv", fifo});
  reader.join();
  EXPECT_EQ(run.exitCode, 0) << run.err;
  expectWholeCsv(received, 1001);
  EXPECT_EQ(namesWhileOpen, std::vector<std::string>{"rows.fifo"});
  EXPECT_TRUE(fs::is_fifo(fifo));
}

TEST(CsvOutputFile, ADashWritesTheCsvAloneToStandardOutputAndTheReportToStderr) {
  const CliRun run = runCliArgs({"run", "example-2.6", "--csv", "-"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  expectWholeCsv(run.out, 1001);
  EXPECT_NE(run.err.find("Reached:         yes"), std::string::npos) << run.err;
}

TEST(CsvOutputFile, ADirectoryOrAMissingDirectoryIsBadInputNamingTheFlag) {
  const TempDirectory directory;
  for (const std::string& csv : {directory.path(), directory.file("missing/run.csv")}) {
    const CliRun run = runCliArgs({"run", "example-2.6", "--csv", csv});
    EXPECT_EQ(run.exitCode, 2) << csv;
    EXPECT_EQ(run.err.rfind("redundancy-cli: --csv: cannot write '" + csv + "': ", 0), 0u)
        << run.err;
  }
  EXPECT_TRUE(namesIn(directory).empty());
}

// A kill -9 cannot be cleaned up after: the old file is still whole, and what the killed run
// wrote lies under a name that says it is partial.
TEST(CsvOutputProcess, AKilledRunLeavesTheOldFileAndAFileNamedPartial) {
  const TempDirectory directory;
  const std::string csv = directory.write("run.csv", kOldContent);
  CliProcess run({"run", "example-2.6", "--steps", "1000000", "--csv", csv},
                 directory.file("out.txt"), directory.file("err.txt"));
  ASSERT_TRUE(run.started());
  const std::string partial = directory.file(".run.csv.partial-" + std::to_string(run.pid()));
  ASSERT_TRUE(waitFor([&] { return fs::exists(partial) && fs::file_size(partial) > 0; },
                      std::chrono::milliseconds(1500)));
  run.signal(SIGKILL);
  EXPECT_EQ(run.wait(), -SIGKILL);
  EXPECT_EQ(readText(csv), kOldContent);
  EXPECT_EQ(readText(partial).rfind("t_s,", 0), 0u);
}

// Two runs onto one path, with different columns (15 and 17): each renames a whole file, the
// last rename wins, and nothing of the other is mixed in.
TEST(CsvOutputProcess, TwoRunsOnOnePathLeaveOneWholeFile) {
  const TempDirectory directory;
  const std::string csv = directory.write("run.csv", kOldContent);
  CliProcess first({"run", "example-2.6", "--steps", "10000", "--csv", csv},
                   directory.file("out1.txt"), directory.file("err1.txt"));
  CliProcess second({"run", "draw-a-path", "--steps", "10000", "--csv", csv},
                    directory.file("out2.txt"), directory.file("err2.txt"));
  EXPECT_EQ(first.wait(), 0) << readText(directory.file("err1.txt"));
  EXPECT_EQ(second.wait(), 0) << readText(directory.file("err2.txt"));
  const std::string text = readText(csv);
  expectWholeCsv(text, 10001);
  const int columns = fieldCount(lines(text).front());
  EXPECT_TRUE(columns == 15 || columns == 17) << columns;
  for (const std::string& name : namesIn(directory))
    EXPECT_EQ(name.find("partial"), std::string::npos) << name;
}

// A write that fails in the middle of a run, into the temporary file: the file size limit
// (RLIMIT_FSIZE, with SIGXFSZ ignored so that write(2) returns EFBIG) stands in for a disk that
// fills up, without mounting one. The cause is named, the exit is 1, the old file stays.
TEST(CsvOutputProcess, AWriteThatFailsMidRunNamesTheCauseAndKeepsTheOldFile) {
  const TempDirectory directory;
  const std::string csv = directory.write("run.csv", kOldContent);
  const std::string errPath = directory.file("err.txt");
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const rlimit limit{100000, 100000};  // below the ~210 kB of the run's CSV
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);
    const int err = ::open(errPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(err, 2);
    ::execl(REDLAB_CLI_BINARY, REDLAB_CLI_BINARY, "run", "example-2.6", "--csv", csv.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  const std::string err = readText(errPath);
  EXPECT_NE(err.find("--csv: writing '" + csv + "' failed: File too large"), std::string::npos)
      << err;
  EXPECT_EQ(readText(csv), kOldContent);
  EXPECT_EQ(namesIn(directory), (std::vector<std::string>{"err.txt", "run.csv"}));
}

}  // namespace
}  // namespace redlab::cli::testing
