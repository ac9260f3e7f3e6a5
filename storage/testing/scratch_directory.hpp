// Test support (header only, not part of lf_storage): a fresh directory under the system temp
// directory for one test's database files, removed with everything in it at scope exit.
#pragma once

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <random>
#include <string>
#include <system_error>

namespace lf::storage::test_support {

class ScratchDirectory {
 public:
  ScratchDirectory() : path_(unique_path()) { std::filesystem::create_directories(path_); }
  ~ScratchDirectory() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDirectory(const ScratchDirectory&) = delete;
  ScratchDirectory& operator=(const ScratchDirectory&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  static std::filesystem::path unique_path() {
    std::random_device random;
    const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
    return std::filesystem::temp_directory_path() / std::string("lf_storage_")
                                                        .append(std::to_string(getpid()))
                                                        .append("_")
                                                        .append(std::to_string(ticks))
                                                        .append("_")
                                                        .append(std::to_string(random()));
  }

  std::filesystem::path path_;
};

}  // namespace lf::storage::test_support
