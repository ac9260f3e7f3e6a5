// Every heartbeat of lf/heartbeat that a test's own DDS reader hears, with when it arrived: a
// thread of its own takes them as they come, so arrival times hold while the test is busy (e.g.
// blocked on a TCP reply that the heartbeat beats).
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

#include "fleet_api/fleet_dds.hpp"

namespace lf::test {

struct HeardHeartbeat {
  std::chrono::steady_clock::time_point arrived;
  std::chrono::system_clock::time_point arrived_unix;
  fleet::ServerHeartbeat heartbeat;
};

class HeartbeatLog {
 public:
  // `participant` must outlive the log.
  explicit HeartbeatLog(const dds::Participant& participant)
      : reader_(participant), thread_([this](std::stop_token stop) { listen(stop); }) {}
  ~HeartbeatLog() {
    thread_.request_stop();
    if (thread_.joinable()) thread_.join();
  }
  HeartbeatLog(const HeartbeatLog&) = delete;
  HeartbeatLog& operator=(const HeartbeatLog&) = delete;

  std::size_t size() const {
    std::lock_guard lock(mutex_);
    return heard_.size();
  }
  // The heartbeats heard so far, from index `first` on.
  std::vector<HeardHeartbeat> since(std::size_t first) const {
    std::lock_guard lock(mutex_);
    if (first >= heard_.size()) return {};
    return {heard_.begin() + static_cast<std::ptrdiff_t>(first), heard_.end()};
  }
  // The first heartbeat from index `first` on that `wanted` accepts, waiting at most `timeout`.
  std::optional<HeardHeartbeat> wait_for(
      std::size_t first, const std::function<bool(const fleet::ServerHeartbeat&)>& wanted,
      std::chrono::steady_clock::duration timeout) const {
    std::unique_lock lock(mutex_);
    std::optional<HeardHeartbeat> found;
    arrived_.wait_for(lock, timeout, [&] {
      for (; first < heard_.size(); ++first) {
        if (wanted(heard_[first].heartbeat)) {
          found = heard_[first];
          return true;
        }
      }
      return false;
    });
    return found;
  }
  // Texts of the samples the reader's validation dropped.
  std::vector<std::string> rejections() const {
    std::lock_guard lock(mutex_);
    return rejections_;
  }

 private:
  void listen(std::stop_token stop) {
    while (!stop.stop_requested()) {
      if (!reader_.wait_for_data(std::chrono::milliseconds(20))) continue;
      std::vector<fleet::ServerHeartbeat> taken = reader_.take();
      const auto arrived = std::chrono::steady_clock::now();
      const auto arrived_unix = std::chrono::system_clock::now();
      std::lock_guard lock(mutex_);
      for (auto& heartbeat : taken) heard_.push_back({arrived, arrived_unix, std::move(heartbeat)});
      for (auto& why : reader_.take_rejections()) rejections_.push_back(std::move(why));
      arrived_.notify_all();
    }
  }

  dds::HeartbeatReader reader_;  // the listening thread's only
  mutable std::mutex mutex_;
  mutable std::condition_variable arrived_;
  std::vector<HeardHeartbeat> heard_;
  std::vector<std::string> rejections_;
  std::jthread thread_;  // last: starts once the rest is made
};

}  // namespace lf::test
