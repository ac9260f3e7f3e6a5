#include "clients/reconnect_backoff.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace lf::clients {
namespace {

std::uint64_t seed_of(const BackoffOptions& options) {
  if (options.seed) return *options.seed;
  std::random_device device;
  return (static_cast<std::uint64_t>(device()) << 32) ^ device();
}

void check(const BackoffOptions& options) {
  if (options.initial.count() <= 0) {
    throw std::invalid_argument("backoff.initial: must be positive");
  }
  if (options.max < options.initial) {
    throw std::invalid_argument("backoff.max: must not be less than backoff.initial");
  }
  if (!(options.factor >= 1.0)) throw std::invalid_argument("backoff.factor: must be at least 1");
  if (!(options.jitter >= 0.0 && options.jitter <= 1.0)) {
    throw std::invalid_argument("backoff.jitter: must be in [0, 1]");
  }
}

}  // namespace

ReconnectBackoff::ReconnectBackoff(const BackoffOptions& options) : options_(options) {
  check(options_);
  random_.seed(seed_of(options_));
}

std::chrono::milliseconds ReconnectBackoff::next_delay() {
  const double cap = static_cast<double>(options_.max.count());
  // pow may overflow to infinity for a long outage; min() still gives the cap.
  const double base = std::min(
      cap, static_cast<double>(options_.initial.count()) * std::pow(options_.factor, attempt_));
  ++attempt_;
  std::uniform_real_distribution<double> spread(-options_.jitter, options_.jitter);
  const double jittered = std::clamp(base * (1.0 + spread(random_)), 0.0, cap);
  return std::chrono::milliseconds(std::llround(jittered));
}

}  // namespace lf::clients
