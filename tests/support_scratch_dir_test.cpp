// tests/support/scratch_dir.hpp: a unique directory per test, named after it, removed with its
// contents at scope exit unless LF_KEEP_TEST_FILES is set.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <optional>
#include <string>

#include "tests/support/scratch_dir.hpp"

namespace lf::test {
namespace {

namespace fs = std::filesystem;

// Sets (or unsets, with nullopt) an environment variable for one scope, then restores it.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const std::optional<std::string>& value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    apply(value);
  }
  ~ScopedEnv() { apply(old_); }
  ScopedEnv(const ScopedEnv&) = delete;
  ScopedEnv& operator=(const ScopedEnv&) = delete;

 private:
  void apply(const std::optional<std::string>& value) const {
    if (value)
      ::setenv(name_.c_str(), value->c_str(), 1);
    else
      ::unsetenv(name_.c_str());
  }
  std::string name_;
  std::optional<std::string> old_;
};

TEST(ScratchDir, IsANewDirectoryNamedAfterTheTestAndThePid) {
  const ScopedEnv keep("LF_KEEP_TEST_FILES", std::nullopt);
  const ScratchDir scratch;
  EXPECT_EQ(scratch.path().parent_path(), fs::temp_directory_path());
  EXPECT_EQ(
      scratch.path().filename().string(),
      "lf_ScratchDir.IsANewDirectoryNamedAfterTheTestAndThePid_" + std::to_string(::getpid()));
  EXPECT_TRUE(fs::is_directory(scratch.path()));
  EXPECT_TRUE(fs::is_empty(scratch.path()));
  EXPECT_EQ(scratch.file("a.db"), scratch.path() / "a.db");
}

TEST(ScratchDir, IsRemovedWithEverythingInIt) {
  const ScopedEnv keep("LF_KEEP_TEST_FILES", std::nullopt);
  fs::path path;
  {
    const ScratchDir scratch;
    path = scratch.path();
    fs::create_directories(path / "logs" / "deep");
    std::ofstream(path / "logs" / "deep" / "server.log") << "text";
    std::ofstream(path / "fleet.json") << "{}";
  }
  EXPECT_FALSE(fs::exists(path)) << path;
}

TEST(ScratchDir, TwoInOneTestAreDifferentDirectories) {
  const ScopedEnv keep("LF_KEEP_TEST_FILES", std::nullopt);
  const ScratchDir first, second;
  EXPECT_NE(first.path(), second.path());
  EXPECT_TRUE(fs::is_directory(first.path()));
  EXPECT_TRUE(fs::is_directory(second.path()));
}

TEST(ScratchDir, AStaleDirectoryOfTheSameNameIsLeftAlone) {
  const ScopedEnv keep("LF_KEEP_TEST_FILES", std::nullopt);
  const fs::path stale =
      fs::temp_directory_path() /
      ("lf_ScratchDir.AStaleDirectoryOfTheSameNameIsLeftAlone_" + std::to_string(::getpid()));
  fs::create_directories(stale);
  std::ofstream(stale / "old.txt") << "old";
  {
    const ScratchDir scratch;
    EXPECT_NE(scratch.path(), stale);
    EXPECT_TRUE(fs::is_empty(scratch.path()));
  }
  EXPECT_TRUE(fs::exists(stale / "old.txt"));
  fs::remove_all(stale);
}

TEST(ScratchDir, ALabelIsPartOfTheNameAndMadeSafe) {
  const ScopedEnv keep("LF_KEEP_TEST_FILES", std::nullopt);
  const ScratchDir scratch("db/run 1");
  EXPECT_EQ(scratch.path().parent_path(), fs::temp_directory_path());
  EXPECT_EQ(
      scratch.path().filename().string(),
      "lf_ScratchDir.ALabelIsPartOfTheNameAndMadeSafe.db_run_1_" + std::to_string(::getpid()));
}

TEST(ScratchDir, IsKeptWhenLfKeepTestFilesIsSet) {
  fs::path path;
  {
    const ScopedEnv keep("LF_KEEP_TEST_FILES", "1");
    const ScratchDir scratch;
    path = scratch.path();
    std::ofstream(path / "server.log") << "kept for debugging";
  }
  EXPECT_TRUE(fs::exists(path / "server.log")) << path;
  fs::remove_all(path);
  {
    const ScopedEnv keep("LF_KEEP_TEST_FILES", "");  // empty: not set
    const ScratchDir scratch;
    path = scratch.path();
  }
  EXPECT_FALSE(fs::exists(path)) << path;
}

}  // namespace
}  // namespace lf::test
