// SPDX-License-Identifier: GPL-3.0-or-later
// The CLI's output, byte for byte, for every command line of golden/commands.txt, as recorded in
// golden/expected.txt. Moving code must not change what a student's script reads; a change of
// output that is meant is recorded again with REDLAB_GOLDEN_UPDATE=1 and reviewed as a diff.
//
// Each record holds the exit code, stdout, stderr and every file the command wrote into its
// scratch directory ({tmp} in a command line). Outputs up to kInlineLimit bytes are kept as they
// are; longer ones (the CSV files, long JSON runs) by their size, line count and FNV-1a hash, so
// that the file stays readable. The checkout's path and the scratch directory are written as
// <root> and <tmp>, so that the record does not depend on where the tree lives.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "cli_runner.h"
#include "temp_directory.h"

namespace redlab::cli::testing {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kInlineLimit = 6000;

std::string readWhole(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void replaceAll(std::string& text, const std::string& from, const std::string& to) {
  if (from.empty())
    return;
  for (std::size_t at = text.find(from); at != std::string::npos;
       at = text.find(from, at + to.size()))
    text.replace(at, from.size(), to);
}

std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t hash = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

// One output of a command as the record shows it: "NAME SIZE\n<bytes>\n", or for a long one
// "NAME SIZE lines L fnv1a HASH\n".
std::string describeOutput(const std::string& name, const std::string& bytes) {
  std::ostringstream record;
  record << name << ' ' << bytes.size();
  if (bytes.size() <= kInlineLimit) {
    record << '\n' << bytes << '\n';
  } else {
    record << " lines " << std::count(bytes.begin(), bytes.end(), '\n') << " fnv1a " << std::hex
           << std::setw(16) << std::setfill('0') << fnv1a(bytes) << '\n';
  }
  return record.str();
}

std::vector<std::string> splitWords(const std::string& line) {
  std::istringstream words(line);
  std::vector<std::string> args;
  for (std::string word; words >> word;)
    args.push_back(word);
  return args;
}

// The record of one command line, run in-process in a fresh scratch directory.
std::string recordOf(const std::string& line) {
  const TempDirectory scratch;
  const std::string tmp = scratch.path();
  const std::string root = REDLAB_SOURCE_DIR;
  std::vector<std::string> args = splitWords(line);
  for (std::string& arg : args) {
    replaceAll(arg, "{tmp}", tmp);
    replaceAll(arg, "{root}", root);
  }
  const CliRun run = runCliArgs(args);
  const auto normalised = [&](std::string text) {
    replaceAll(text, tmp, "<tmp>");
    replaceAll(text, root, "<root>");
    return text;
  };
  std::string record = "$ " + line + "\nexit " + std::to_string(run.exitCode) + '\n';
  record += describeOutput("stdout", normalised(run.out));
  record += describeOutput("stderr", normalised(run.err));
  std::vector<fs::path> written;
  for (const fs::directory_entry& entry : fs::recursive_directory_iterator(scratch.path()))
    if (entry.is_regular_file())
      written.push_back(entry.path());
  std::sort(written.begin(), written.end());
  for (const fs::path& file : written)
    record += describeOutput("file " + fs::relative(file, scratch.path()).generic_string(),
                             normalised(readWhole(file)));
  return record;
}

std::vector<std::string> commandLines() {
  std::ifstream in(fs::path(REDLAB_SOURCE_DIR) / "tests/cli/golden/commands.txt");
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#')
      lines.push_back(line);
  return lines;
}

// Splits expected.txt at the lines that start a record ("$ "), reading each output by its size
// so that an output that itself holds such a line does not end a record early.
std::vector<std::string> expectedRecords(const std::string& text) {
  std::vector<std::string> records;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t start = at;
    const auto nextLine = [&] {
      const std::size_t end = text.find('\n', at);
      const std::string line = text.substr(at, end - at);
      at = end == std::string::npos ? text.size() : end + 1;
      return line;
    };
    nextLine();  // "$ command"
    nextLine();  // "exit N"
    while (at < text.size() && text.compare(at, 2, "$ ") != 0) {
      std::istringstream header(nextLine());
      std::string name;
      std::size_t size = 0;
      header >> name;
      if (name == "file")
        header >> name;
      header >> size;
      std::string rest;
      if (!(header >> rest))
        at += size + 1;  // the inline bytes and their closing newline
    }
    records.push_back(text.substr(start, at - start));
  }
  return records;
}

// The first line where two records differ, for a failure message a reader can act on.
std::string firstDifference(const std::string& expected, const std::string& actual) {
  std::istringstream a(expected);
  std::istringstream b(actual);
  std::string lineA;
  std::string lineB;
  for (int number = 1;; ++number) {
    const bool moreA = static_cast<bool>(std::getline(a, lineA));
    const bool moreB = static_cast<bool>(std::getline(b, lineB));
    if (!moreA && !moreB)
      return "no difference";
    if (!moreA || !moreB || lineA != lineB)
      return "line " + std::to_string(number) + ":\n  expected: " + (moreA ? lineA : "<end>") +
             "\n  actual:   " + (moreB ? lineB : "<end>");
  }
}

TEST(GoldenOutput, EveryRecordedCommandPrintsWhatItPrinted) {
  const std::vector<std::string> lines = commandLines();
  ASSERT_GE(lines.size(), 200u) << "golden/commands.txt is missing or short";
  const fs::path expectedPath = fs::path(REDLAB_SOURCE_DIR) / "tests/cli/golden/expected.txt";

  if (const char* update = std::getenv("REDLAB_GOLDEN_UPDATE"); update && *update == '1') {
    std::ofstream out(expectedPath, std::ios::binary);
    for (const std::string& line : lines)
      out << recordOf(line);
    GTEST_SKIP() << "recorded " << lines.size() << " commands into " << expectedPath;
  }

  const std::vector<std::string> expected = expectedRecords(readWhole(expectedPath));
  ASSERT_EQ(expected.size(), lines.size())
      << "golden/expected.txt holds another set of commands; record it again "
         "(REDLAB_GOLDEN_UPDATE=1) after reviewing commands.txt";
  int differing = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string actual = recordOf(lines[i]);
    if (actual != expected[i]) {
      ++differing;
      ADD_FAILURE() << "$ " << lines[i] << "\n" << firstDifference(expected[i], actual);
    }
  }
  EXPECT_EQ(differing, 0) << "of " << lines.size() << " commands";
}

}  // namespace
}  // namespace redlab::cli::testing
