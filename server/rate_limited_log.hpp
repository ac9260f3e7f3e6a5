// A stderr line at most once a period, with how many like it were held back since: a flood of
// bad samples from the network must not become a flood of log lines.
#pragma once

#include <chrono>
#include <cstdint>
#include <mutex>
#include <string>

namespace lf::server {

class RateLimitedLog {
 public:
  explicit RateLimitedLog(std::string prefix,
                          std::chrono::milliseconds period = std::chrono::seconds(1))
      : prefix_(std::move(prefix)), period_(period) {}

  // Writes "prefix: line" now, or counts it for the next line. Thread-safe.
  void write(const std::string& line);

 private:
  using Clock = std::chrono::steady_clock;
  std::string prefix_;
  std::chrono::milliseconds period_;
  std::mutex mutex_;
  Clock::time_point last_{};
  std::uint64_t held_back_ = 0;
};

}  // namespace lf::server
