// Tests of core/file_util.h: atomic writes leave nothing half-written, and the
// plotting script runner reports each way a plot can be skipped.
#include "core/file_util.h"

#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace mtmr {
namespace internal {
namespace {

std::string Contents(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

class FileUtil : public ::testing::Test {
 protected:
  void SetUp() override {
    char dir_template[] = "/tmp/mtmr_file_util_test_XXXXXX";
    ASSERT_NE(::mkdtemp(dir_template), nullptr);
    dir_ = dir_template;
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  // The names in dir_, sorted.
  std::string Listing() const {
    std::string names;
    for (const auto& entry : std::filesystem::directory_iterator(dir_))
      names += entry.path().filename().string() + " ";
    return names;
  }
  std::string dir_;
};

TEST_F(FileUtil, WritesAndReplacesAFileWithoutTemporaries) {
  const std::string path = dir_ + "/out.txt";
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(path, "first", &error)) << error;
  ASSERT_TRUE(WriteFileAtomically(path, "second", &error)) << error;
  EXPECT_EQ(Contents(path), "second");
  EXPECT_EQ(Listing(), "out.txt ");
}

TEST_F(FileUtil, AFailedWriteOfOneFileChangesNoneOfThem) {
  const std::string kept = dir_ + "/kept.txt";
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(kept, "old", &error)) << error;
  EXPECT_FALSE(WriteFilesAtomically({{kept, "new"}, {dir_ + "/missing/x.txt", "x"}}, &error));
  EXPECT_NE(error.find("cannot write"), std::string::npos) << error;
  EXPECT_EQ(Contents(kept), "old");
  EXPECT_EQ(Listing(), "kept.txt ");
}

TEST_F(FileUtil, PlotScriptSkipsSayWhy) {
  std::string message;
  EXPECT_FALSE(RunPlotScript(dir_ + "/no-python", "x.py", {}, "", &message));
  EXPECT_EQ(message, "plot skipped: " + dir_ + "/no-python is not available (the CSV is written)");
  EXPECT_FALSE(RunPlotScript("/bin/sh", dir_ + "/none.py", {}, "set MTMR_PLOT_SCRIPT", &message));
  EXPECT_EQ(message, "plot skipped: the plot script '" + dir_ +
                         "/none.py' is not readable (set MTMR_PLOT_SCRIPT; the CSV is written)");
  // /bin/sh stands in for the interpreter: the "script" exits with the status
  // its argument names.
  const std::string script = dir_ + "/exit.sh";
  ASSERT_TRUE(WriteFileAtomically(script, "exit \"$1\"\n", nullptr));
  EXPECT_TRUE(RunPlotScript("/bin/sh", script, {"0"}, "", &message));
  EXPECT_FALSE(RunPlotScript("/bin/sh", script, {"3"}, "", &message));
  EXPECT_EQ(message, "plot skipped: matplotlib is not available to /bin/sh (the CSV is written)");
  EXPECT_FALSE(RunPlotScript("/bin/sh", script, {"7"}, "", &message));
  EXPECT_EQ(message, "plot skipped: the plot script failed (status 7; the CSV is written)");
}

}  // namespace
}  // namespace internal
}  // namespace mtmr
