// lf-sim as a perception system: sends report_obstacles to lf-server over TCP (LineClient) from a
// thread of its own, at most at a rate, reconnecting every second, counting what got through.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "clients/line_client.hpp"
#include "fleet_api/api_requests.hpp"

namespace lf::sim {

struct ReportTarget {
  std::string host = "127.0.0.1";  // IPv4
  unsigned short port = 0;
  std::optional<std::string> token;  // sent in hello, which makes it the connection's
  double rate_hz = 10;               // at most this many reports per wall-clock second
  std::string name() const { return std::string(host).append(":").append(std::to_string(port)); }
};

struct ReportCounts {
  std::size_t sent = 0;        // accepted: the server replied ok
  std::size_t failed = 0;      // due but not accepted: no connection, no reply or an error reply
  std::size_t superseded = 0;  // replaced by a newer one before it could go (sender busy)
  std::string last_error;      // the newest failure's reason; empty: none yet
};

// The simulation thread offers each report as it is due and never waits on the network; the
// sender thread sends the newest offer, no sooner than 1 / rate after the previous attempt. It
// opens each connection with hello (protocol 1, client "lf-sim", the token). A connection that
// fails (refused, no reply within 1 s, closed) is dropped and retried a second later; reports
// due meanwhile count as failed. Each outage is logged once, and so is its end.
class ObstacleReporter {
 public:
  using Log = std::function<void(const std::string&)>;

  // Starts the sender thread. Throws std::invalid_argument for a rate that is not positive.
  ObstacleReporter(ReportTarget target, Log log);
  ~ObstacleReporter();  // stop()
  ObstacleReporter(const ObstacleReporter&) = delete;
  ObstacleReporter& operator=(const ObstacleReporter&) = delete;

  void offer(api::ReportObstaclesRequest report);
  // Sends nothing more (a report on the wire gets its reply, at most 1 s) and joins the thread.
  void stop();
  ReportCounts counts() const;

 private:
  using Clock = std::chrono::steady_clock;
  void run();
  // The reason it was not accepted; empty when it was.
  std::string deliver(const api::ReportObstaclesRequest& report);
  std::string connect();
  std::string drop_connection(const std::string& why);
  void complain(const std::string& line);

  ReportTarget target_;
  Log log_;
  Clock::duration period_;
  // Touched by the sender thread only.
  std::unique_ptr<clients::LineClient> client_;
  Clock::time_point next_connect_{};
  std::string connection_error_;  // why there is no connection: also the reason of reports due
                                  // while waiting to retry
  bool complained_ = false;
  bool ever_connected_ = false;
  std::int64_t next_id_ = 0;
  // Shared with the simulation thread.
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<api::ReportObstaclesRequest> pending_;
  bool stopping_ = false;
  ReportCounts counts_;
  std::thread sender_;  // last: starts once everything above is ready
};

}  // namespace lf::sim
