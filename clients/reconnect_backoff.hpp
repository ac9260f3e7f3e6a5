// The delays between reconnection attempts: exponential, capped, with seeded jitter.
// Implements "exponential backoff with jitter" (e.g. AWS Architecture Blog, 2015), bounded above.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <random>

namespace lf::clients {

struct BackoffOptions {
  std::chrono::milliseconds initial{100};  // the first delay
  std::chrono::milliseconds max{5000};     // no delay is longer, jitter included
  double factor = 2.0;                     // each delay is `factor` times the previous one (>= 1)
  double jitter = 0.2;                // fraction in [0, 1]: a delay d becomes d * (1 ± jitter)
  std::optional<std::uint64_t> seed;  // the jitter's seed; nullopt: std::random_device
};

// Delay n (from 0) is min(max, initial * factor^n * (1 + u)), u uniform in [-jitter, +jitter]:
// the same seed gives the same delays. reset() after a successful connection.
class ReconnectBackoff {
 public:
  // Throws std::invalid_argument for a negative or zero initial, max < initial, factor < 1 or
  // jitter outside [0, 1].
  explicit ReconnectBackoff(const BackoffOptions& options);

  // The delay before the next attempt; advances the schedule.
  std::chrono::milliseconds next_delay();
  // Back to the first delay (the random sequence goes on).
  void reset() { attempt_ = 0; }
  int attempts() const { return attempt_; }

 private:
  BackoffOptions options_;
  std::mt19937_64 random_;
  int attempt_ = 0;
};

}  // namespace lf::clients
