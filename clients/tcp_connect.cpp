// Connecting to lf-server over TCP within a deadline, for LineClient and FleetConnection.
#include "clients/tcp_connect.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <optional>
#include <utility>

namespace lf::clients {
namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left, 1 << 30));
}

// The address of host:port, or the resolver's error in `error`.
std::optional<sockaddr_in> resolve(const std::string& host, unsigned short port,
                                   std::string& error) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int code = ::getaddrinfo(host.c_str(), nullptr, &hints, &found); code != 0) {
    error = std::string("cannot resolve host: ").append(::gai_strerror(code));
    return std::nullopt;
  }
  sockaddr_in address = *reinterpret_cast<const sockaddr_in*>(found->ai_addr);
  ::freeaddrinfo(found);
  address.sin_port = htons(port);
  return address;
}

// "5 s", "500 ms": how long a connect waited, in the error.
std::string duration_text(std::chrono::milliseconds timeout) {
  if (timeout.count() % 1000 == 0) return std::to_string(timeout.count() / 1000) + " s";
  return std::to_string(timeout.count()) + " ms";
}

// Waits for a non-blocking connect to finish: "" on success, else what went wrong.
std::string finish_connect(int fd, int wakeup_fd, std::chrono::milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  pollfd waits[2] = {{fd, POLLOUT, 0}, {wakeup_fd, POLLIN, 0}};
  for (;;) {
    const int ready = ::poll(waits, wakeup_fd >= 0 ? 2 : 1, remaining_ms(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return std::strerror(errno);
    if (ready == 0) return "no answer within " + duration_text(timeout);
    if (wakeup_fd >= 0 && waits[1].revents != 0) return "cancelled";
    int error = 0;
    socklen_t size = sizeof error;
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size);
    return error == 0 ? "" : std::strerror(error);
  }
}

}  // namespace

UniqueFd::~UniqueFd() {
  reset();
}

UniqueFd& UniqueFd::operator=(UniqueFd&& other) noexcept {
  if (this != &other) {
    reset();
    fd_ = other.release();
  }
  return *this;
}

int UniqueFd::release() {
  return std::exchange(fd_, -1);
}

void UniqueFd::reset() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

std::string endpoint(const std::string& host, unsigned short port) {
  return std::string(host).append(":").append(std::to_string(port));
}

TcpConnection connect_tcp(const std::string& host, unsigned short port,
                          std::chrono::milliseconds timeout, int wakeup_fd) {
  TcpConnection result;
  const auto address = resolve(host, port, result.error);
  if (!address) return result;
  // Non-blocking for the connect only: a blocking connect() waits as long as the kernel retries.
  UniqueFd fd(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
  if (!fd.valid()) {
    result.error = std::strerror(errno);
    return result;
  }
  if (::connect(fd.get(), reinterpret_cast<const sockaddr*>(&*address), sizeof *address) != 0)
    result.error = errno == EINPROGRESS ? finish_connect(fd.get(), wakeup_fd, timeout)
                                        : std::string(std::strerror(errno));
  if (!result.error.empty()) return result;
  ::fcntl(fd.get(), F_SETFL, ::fcntl(fd.get(), F_GETFL) & ~O_NONBLOCK);
  result.socket = std::move(fd);
  return result;
}

}  // namespace lf::clients
