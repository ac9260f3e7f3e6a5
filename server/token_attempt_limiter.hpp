// Bounds token guessing on the TCP API: failed token checks are counted per connection and per
// source address, and past either bound every token check there is refused for a pause.
#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace lf::server {

struct TokenAttemptLimits {
  std::size_t per_connection = 5;  // failed tokens on one connection before its pause
  std::size_t per_address = 20;    // failed tokens from one address within `window`
  std::chrono::milliseconds window{60000};
  std::chrono::milliseconds pause{30000};  // token checks refused, right tokens too
};

// Shared by all connections of a server (thread-safe); each connection keeps its own count in a
// TokenAttemptLimiter::Connection that only its thread touches.
class TokenAttemptLimiter {
 public:
  using Clock = std::chrono::steady_clock;
  using Now = std::function<Clock::time_point()>;

  struct Connection {
    std::size_t failures = 0;  // since its last pause
    Clock::time_point paused_until{};
  };

  explicit TokenAttemptLimiter(TokenAttemptLimits limits = {}, Now now = Clock::now);

  // How much longer token checks are refused for this connection from `address`; zero: go on.
  std::chrono::milliseconds refused_for(const std::string& address, const Connection& connection);
  // Counts a token the server does not know; the one that reaches a bound starts the pause, and
  // then it returns true (for the server's log).
  bool failed(const std::string& address, Connection& connection);

  const TokenAttemptLimits& limits() const { return limits_; }
  // Addresses with failures or a pause remembered (bounded: quiet ones are forgotten).
  std::size_t tracked_addresses();

 private:
  struct Address {
    std::deque<Clock::time_point> failures;  // within the window, oldest first
    Clock::time_point paused_until{};
  };

  void forget_quiet_addresses(Clock::time_point now);

  TokenAttemptLimits limits_;
  Now now_;
  std::mutex mutex_;
  std::map<std::string, Address> addresses_;
};

}  // namespace lf::server
