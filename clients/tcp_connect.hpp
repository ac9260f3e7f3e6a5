// Connecting to lf-server over TCP within a deadline, for LineClient and FleetConnection: an
// address that never answers (blackholed, firewalled) fails after the timeout instead of after
// the kernel's minutes of SYN retries.
#pragma once

#include <chrono>
#include <string>

namespace lf::clients {

// An owned file descriptor, closed on destruction.
class UniqueFd {
 public:
  UniqueFd() = default;
  explicit UniqueFd(int fd) : fd_(fd) {}
  ~UniqueFd();
  UniqueFd(UniqueFd&& other) noexcept : fd_(other.release()) {}
  UniqueFd& operator=(UniqueFd&& other) noexcept;
  UniqueFd(const UniqueFd&) = delete;
  UniqueFd& operator=(const UniqueFd&) = delete;

  int get() const { return fd_; }
  bool valid() const { return fd_ >= 0; }
  int release();
  void reset();

 private:
  int fd_ = -1;
};

// One connect attempt: a connected socket (blocking, close-on-exec), or why there is none.
struct TcpConnection {
  UniqueFd socket;
  std::string error;  // empty on success, else e.g. "Connection refused", "no answer within 5 s"
};

// Connects to host:port (an IPv4 address or a host name) within `timeout`. When `wakeup_fd` (if
// not -1) becomes readable the attempt stops with the error "cancelled".
TcpConnection connect_tcp(const std::string& host, unsigned short port,
                          std::chrono::milliseconds timeout, int wakeup_fd = -1);

// "host:port", as errors name the server.
std::string endpoint(const std::string& host, unsigned short port);

}  // namespace lf::clients
