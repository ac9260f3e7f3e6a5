#include "server/rate_limited_log.hpp"

#include <iostream>

namespace lf::server {

void RateLimitedLog::write(const std::string& line) {
  const std::lock_guard lock(mutex_);
  const auto now = Clock::now();
  if (last_ != Clock::time_point{} && now - last_ < period_) {
    ++held_back_;
    return;
  }
  std::cerr << prefix_ << ": " << line;
  if (held_back_ > 0) std::cerr << " (and " << held_back_ << " more since the last line)";
  std::cerr << "\n";
  held_back_ = 0;
  last_ = now;
}

}  // namespace lf::server
