#include "server/token_attempt_limiter.hpp"

#include <algorithm>

namespace lf::server {
namespace {

// Past this many tracked addresses, those with no recent failure and no pause are forgotten.
constexpr std::size_t kTrackedAddresses = 1024;

std::chrono::milliseconds remaining(TokenAttemptLimiter::Clock::time_point until,
                                    TokenAttemptLimiter::Clock::time_point now) {
  if (until <= now) return std::chrono::milliseconds(0);
  return std::chrono::ceil<std::chrono::milliseconds>(until - now);
}

}  // namespace

TokenAttemptLimiter::TokenAttemptLimiter(TokenAttemptLimits limits, Now now)
    : limits_(limits), now_(std::move(now)) {}

std::chrono::milliseconds TokenAttemptLimiter::refused_for(const std::string& address,
                                                           const Connection& connection) {
  const Clock::time_point now = now_();
  std::chrono::milliseconds refused = remaining(connection.paused_until, now);
  std::lock_guard lock(mutex_);
  if (const auto found = addresses_.find(address); found != addresses_.end())
    refused = std::max(refused, remaining(found->second.paused_until, now));
  return refused;
}

bool TokenAttemptLimiter::failed(const std::string& address, Connection& connection) {
  const Clock::time_point now = now_();
  bool paused = false;
  if (++connection.failures >= limits_.per_connection) {
    connection.failures = 0;
    connection.paused_until = now + limits_.pause;
    paused = true;
  }
  std::lock_guard lock(mutex_);
  if (addresses_.size() >= kTrackedAddresses) forget_quiet_addresses(now);
  Address& from = addresses_[address];
  while (!from.failures.empty() && from.failures.front() <= now - limits_.window)
    from.failures.pop_front();
  from.failures.push_back(now);
  if (from.failures.size() >= limits_.per_address) {
    from.failures.clear();
    from.paused_until = now + limits_.pause;
    paused = true;
  }
  return paused;
}

std::size_t TokenAttemptLimiter::tracked_addresses() {
  std::lock_guard lock(mutex_);
  return addresses_.size();
}

void TokenAttemptLimiter::forget_quiet_addresses(Clock::time_point now) {
  std::erase_if(addresses_, [&](const auto& entry) {
    const Address& address = entry.second;
    const bool recent = !address.failures.empty() && address.failures.back() > now - limits_.window;
    return !recent && address.paused_until <= now;
  });
}

}  // namespace lf::server
