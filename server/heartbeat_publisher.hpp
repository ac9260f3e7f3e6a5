// The server's heartbeat on DDS (lf/heartbeat): a thread of its own writes one ServerHeartbeat,
// carrying the live reported obstacles, within milliseconds of every change to them (report,
// removal, expiry) and at least every period, so that agents keep clear of them and notice when
// the server is gone (fleet_api/README.md has the contract).
#pragma once

#include <chrono>
#include <cstdint>
#include <stop_token>
#include <string>
#include <thread>

#include "fleet_api/fleet_dds.hpp"
#include "server/fleet_model.hpp"
#include "server/heartbeat_obstacles.hpp"

namespace lf::server {

struct HeartbeatSettings {
  std::string server_id = "lf-server";    // the topic's key: which server beats
  std::chrono::milliseconds period{100};  // the longest time between two heartbeats
};

class HeartbeatPublisher {
 public:
  // Publishes the first heartbeat at once; `participant` and `fleet` must outlive it.
  HeartbeatPublisher(const dds::Participant& participant, const FleetModel& fleet,
                     HeartbeatSettings settings);
  ~HeartbeatPublisher();  // stops and joins the thread
  HeartbeatPublisher(const HeartbeatPublisher&) = delete;
  HeartbeatPublisher& operator=(const HeartbeatPublisher&) = delete;

 private:
  void run(std::stop_token stop);
  // Takes the live obstacles (the model's mutex only for the copy) and writes one heartbeat;
  // returns when the next is due at the latest.
  std::chrono::steady_clock::time_point beat();
  void report_overflow(const HeartbeatObstacles& obstacles);
  void write(const fleet::ServerHeartbeat& heartbeat);

  const FleetModel& fleet_;
  HeartbeatSettings settings_;
  dds::HeartbeatWriter writer_;
  std::uint64_t sequence_ = 0;
  bool overflowing_ = false;  // obstacles were left out of the last heartbeat
  bool failing_ = false;      // the last write failed (each episode is logged once)
  std::jthread thread_;       // last: starts once everything it uses is made
};

}  // namespace lf::server
