// What a path that is not a regular scenario file is called, before anything opens it: a FIFO
// (which open() would wait on), a device, a directory and a loop of symbolic links.

#include <gtest/gtest.h>

#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "redlab/scenario/scenario.h"

namespace redlab {
namespace file_kind_test {

namespace fs = std::filesystem;

class FileKindTest : public ::testing::Test {
 protected:
  void SetUp() override {
    static std::atomic<int> counter{0};
    directory_ = fs::temp_directory_path() / ("redlab-file-kind-" + std::to_string(::getpid()) +
                                              "-" + std::to_string(counter++));
    fs::create_directories(directory_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(directory_, ignored);
  }
  std::string path(const std::string& name) const { return (directory_ / name).string(); }

  // The message loadScenarioFile() throws for `file`.
  static std::string loadProblem(const std::string& file) {
    try {
      loadScenarioFile(file);
    } catch (const ScenarioError& error) {
      return error.what();
    }
    return "";
  }

  fs::path directory_;
};

TEST_F(FileKindTest, FifoIsNamedAndNeverOpened) {
  const std::string fifo = path("fifo.json");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::optional<std::string> problem = fileKindProblem(fifo);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("is not a regular file (a FIFO)"), std::string::npos) << *problem;
  // Opening a FIFO with no writer would block this test for ever; the reader must not.
  const std::string loaded = loadProblem(fifo);
  EXPECT_NE(loaded.find(fifo + ": is not a regular file (a FIFO)"), std::string::npos) << loaded;
  EXPECT_EQ(loaded.find("not supported"), std::string::npos) << loaded;
}

TEST_F(FileKindTest, LoopOfLinksIsNotAMissingFile) {
  const std::string a = path("a.json");
  const std::string b = path("b.json");
  fs::create_symlink(b, a);
  fs::create_symlink(a, b);
  const std::optional<std::string> problem = fileKindProblem(a);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("too many levels of symbolic links"), std::string::npos) << *problem;
  const std::string loaded = loadProblem(a);
  EXPECT_NE(loaded.find("too many levels of symbolic links"), std::string::npos) << loaded;
  EXPECT_EQ(loaded.find("no such file"), std::string::npos) << loaded;
}

TEST_F(FileKindTest, DeviceDirectoryAndLinkToADeviceAreNamed) {
  EXPECT_NE(fileKindProblem("/dev/null").value_or("").find("(a character device)"),
            std::string::npos);
  EXPECT_NE(fileKindProblem(directory_.string()).value_or("").find("is a directory"),
            std::string::npos);
  // A link is followed: what it leads to is what it is.
  const std::string link = path("zero.json");
  fs::create_symlink("/dev/zero", link);
  EXPECT_NE(fileKindProblem(link).value_or("").find("(a character device)"), std::string::npos);
}

TEST_F(FileKindTest, RegularFileAndNothingAtAllAreNotItsBusiness) {
  const std::string file = path("plain.json");
  std::ofstream(file) << "{}";
  EXPECT_FALSE(fileKindProblem(file).has_value());
  EXPECT_FALSE(fileKindProblem(path("absent.json")).has_value());
  EXPECT_FALSE(fileKindProblem("").has_value());
  // A link to a regular file is a regular file.
  const std::string link = path("link.json");
  fs::create_symlink(file, link);
  EXPECT_FALSE(fileKindProblem(link).has_value());
}

}  // namespace file_kind_test
}  // namespace redlab
