#include "server/heartbeat_publisher.hpp"

#include <algorithm>
#include <iostream>
#include <utility>

#include "fleet_api/lf_fleet.h"

namespace lf::server {

namespace {

using std::chrono::steady_clock;
using std::chrono::system_clock;

fleet::TimeNs unix_ns(system_clock::time_point time) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(time.time_since_epoch()).count();
}

TimeMs unix_ms(system_clock::time_point time) {
  return std::chrono::floor<std::chrono::milliseconds>(time.time_since_epoch()).count();
}

}  // namespace

HeartbeatPublisher::HeartbeatPublisher(const dds::Participant& participant, const FleetModel& fleet,
                                       HeartbeatSettings settings)
    : fleet_(fleet),
      settings_(std::move(settings)),
      writer_(participant),
      thread_([this](std::stop_token stop) { run(stop); }) {}

HeartbeatPublisher::~HeartbeatPublisher() {
  thread_.request_stop();
  if (thread_.joinable()) thread_.join();
}

// Sleeps on the model's notification, not a poll: a change wakes it at once, otherwise the
// period or the next expiry does. A change that lands while a heartbeat is being made is seen
// at the next wait, which returns at once: no change is missed, at worst one goes out twice.
void HeartbeatPublisher::run(std::stop_token stop) {
  std::uint64_t seen = fleet_.obstacles_version();
  steady_clock::time_point due = steady_clock::now();
  while (!stop.stop_requested()) {
    seen = fleet_.wait_for_obstacle_change(seen, due, stop);
    if (stop.stop_requested()) return;
    due = beat();
  }
}

steady_clock::time_point HeartbeatPublisher::beat() {
  const system_clock::time_point now = system_clock::now();
  const steady_clock::time_point steady_now = steady_clock::now();
  HeartbeatObstacles obstacles =
      heartbeat_obstacles(fleet_.obstacles(), unix_ms(now), lf_dds_HEARTBEAT_MAX_OBSTACLES);
  report_overflow(obstacles);
  fleet::ServerHeartbeat heartbeat;
  heartbeat.server = settings_.server_id;
  heartbeat.stamp = unix_ns(now);
  heartbeat.sequence = ++sequence_;
  heartbeat.obstacles = std::move(obstacles.carried);
  write(heartbeat);
  steady_clock::time_point due = steady_now + settings_.period;
  if (obstacles.next_expiry) {
    // Due when the first live obstacle expires, to the nanosecond: then it is not live any more.
    const system_clock::time_point expiry{std::chrono::milliseconds(*obstacles.next_expiry)};
    due = std::min(due, steady_now + std::chrono::duration_cast<steady_clock::duration>(
                                         std::max(expiry - now, system_clock::duration::zero())));
  }
  return due;
}

void HeartbeatPublisher::report_overflow(const HeartbeatObstacles& obstacles) {
  const bool overflowing = obstacles.carried.size() < obstacles.live;
  if (overflowing && !overflowing_) {
    std::cerr << "lf-server: heartbeat: " << obstacles.live << " live obstacles, more than the "
              << lf_dds_HEARTBEAT_MAX_OBSTACLES
              << " a heartbeat carries: " << obstacles.live - obstacles.carried.size()
              << " left out (moving ones go first, then by id)\n";
  } else if (!overflowing && overflowing_) {
    std::cerr << "lf-server: heartbeat: all " << obstacles.live << " live obstacles fit again\n";
  }
  overflowing_ = overflowing;
}

void HeartbeatPublisher::write(const fleet::ServerHeartbeat& heartbeat) {
  try {
    writer_.write(heartbeat);
    writer_.flush();  // at once, even when lf-server batches its writes: agents judge by it
    if (failing_) std::cerr << "lf-server: heartbeat: sent again\n";
    failing_ = false;
  } catch (const std::exception& error) {
    if (!failing_) std::cerr << "lf-server: heartbeat not sent: " << error.what() << "\n";
    failing_ = true;
  }
}

}  // namespace lf::server
