// One TCP connection to lf-server for FleetClient: connect with a timeout, send lines, read lines
// with a deadline, and wake a blocked reader from another thread (for prompt shutdown).
#pragma once

#include <chrono>
#include <mutex>
#include <string>

#include "clients/tcp_connect.hpp"
#include "fleet_api/api_line_splitter.hpp"

namespace lf::clients {

// A level-triggered wake-up (an eventfd): once notified, every wait that includes it returns.
class WakeupSignal {
 public:
  WakeupSignal();
  ~WakeupSignal();
  WakeupSignal(const WakeupSignal&) = delete;
  WakeupSignal& operator=(const WakeupSignal&) = delete;

  void notify();
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
};

class FleetConnection {
 public:
  enum class ReadStatus { line, timeout, closed, woken };

  // Connects to host:port (an IPv4 address or a name) within `timeout`; `wakeup` aborts the wait.
  // Throws ConnectionLost saying what failed and what to check.
  FleetConnection(const std::string& host, unsigned short port, std::chrono::milliseconds timeout,
                  const WakeupSignal& wakeup);
  FleetConnection(const FleetConnection&) = delete;
  FleetConnection& operator=(const FleetConnection&) = delete;

  // Sends the whole line (with its '\n'); false when the connection is broken. Thread-safe.
  bool send_line(const std::string& line);
  // The next line from the server (without its '\n'), waiting until `deadline`. One reader at a
  // time. Framing is lf::api::LineSplitter's (no 1 MiB limit here: the server's lines may be long).
  ReadStatus read_line(std::string& line, std::chrono::steady_clock::time_point deadline);

 private:
  UniqueFd socket_;
  int wakeup_fd_ = -1;
  std::mutex send_mutex_;
  api::LineSplitter splitter_;
  std::vector<api::Frame> frames_;  // complete frames not yet returned
  std::size_t next_frame_ = 0;
};

}  // namespace lf::clients
