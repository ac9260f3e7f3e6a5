// get_state's result for the whole fleet, built at most once per period and shared by every
// request meanwhile: many clients polling the fleet cost the model's lock and the JSON once a
// period, not once a request (issue 31, "the API at capacity"). A request that changes the
// fleet (allocator and operator requests) invalidates it, so a client reads its own writes.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>

namespace lf::server {

class StateSnapshots {
 public:
  explicit StateSnapshots(std::chrono::milliseconds max_age) : max_age_(max_age) {}

  // The newest snapshot (JSON text), built anew with `build` when it is older than max_age or
  // was invalidated. Thread-safe; `build` runs under the snapshots' own lock only.
  std::shared_ptr<const std::string> current(const std::function<std::string()>& build);
  void invalidate();

 private:
  using Clock = std::chrono::steady_clock;
  std::chrono::milliseconds max_age_;
  std::mutex mutex_;
  std::shared_ptr<const std::string> snapshot_;
  Clock::time_point built_{};
};

}  // namespace lf::server
