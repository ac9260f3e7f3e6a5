// A scratch directory for one test: new and unique under temp_directory_path(), named after the
// running test and the process id, and removed with everything in it when the helper goes out of
// scope, so that test runs leave nothing behind in /tmp. Set LF_KEEP_TEST_FILES (to anything but
// the empty string) to keep it for debugging: its path is printed then.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace lf::test {

class ScratchDir {
 public:
  // `label` is added to the test's name (outside a test it is the whole name).
  explicit ScratchDir(const std::string& label = "") : path_(create(base_name(label))) {}
  ~ScratchDir() {
    if (keep_requested()) {
      std::cerr << "LF_KEEP_TEST_FILES: kept " << path_.string() << "\n";
      return;
    }
    // A failed test's logs go with the directory: say how to keep them next time.
    if (::testing::UnitTest::GetInstance()->current_test_info() != nullptr &&
        ::testing::Test::HasFailure())
      std::cerr << "removed " << path_.string() << " (set LF_KEEP_TEST_FILES=1 to keep it)\n";
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

  static bool keep_requested() {
    const char* keep = std::getenv("LF_KEEP_TEST_FILES");
    return keep != nullptr && *keep != '\0';
  }

 private:
  // "lf_Suite.Test.label_PID", with characters other than [A-Za-z0-9_.-] made '_'
  // (parameterized tests have '/' in their names).
  static std::string base_name(const std::string& label) {
    std::string name = "lf_";
    if (const auto* test = ::testing::UnitTest::GetInstance()->current_test_info())
      name.append(test->test_suite_name()).append(".").append(test->name());
    if (!label.empty()) name.append(name.size() > 3 ? "." : "").append(label);
    for (char& c : name)
      if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '.' && c != '-') c = '_';
    return name.append("_").append(std::to_string(::getpid()));
  }

  // A directory that did not exist: a second helper with the same name in one test, or a stale
  // directory of a process with the same pid, gets the next free suffix.
  static std::filesystem::path create(const std::string& name) {
    const auto temp = std::filesystem::temp_directory_path();
    for (int i = 0; i < 1000; ++i) {
      auto candidate = temp / (i == 0 ? name : name + "_" + std::to_string(i));
      if (std::filesystem::create_directory(candidate)) return candidate;
    }
    throw std::runtime_error("ScratchDir: no free name for " + (temp / name).string());
  }

  std::filesystem::path path_;
};

}  // namespace lf::test
