#include "clients/fleet_connection.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <system_error>

#include "clients/fleet_errors.hpp"

namespace lf::clients {
namespace {

using Clock = std::chrono::steady_clock;

// The server's own lines are not bound by the 1 MiB request limit (docs/api.md, transport).
constexpr std::size_t kMaxServerLineBytes = std::size_t{1} << 30;

std::string endpoint(const std::string& host, unsigned short port) {
  return std::string(host).append(":").append(std::to_string(port));
}

[[noreturn]] void unreachable(const std::string& host, unsigned short port,
                              const std::string& why) {
  const std::string where = endpoint(host, port);
  throw ConnectionLost(std::string("cannot reach lf-server at ")
                           .append(where)
                           .append(": ")
                           .append(why)
                           .append(" (is lf-server running at ")
                           .append(where)
                           .append("?)"));
}

int remaining_ms(Clock::time_point deadline) {
  const auto left =
      std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
  return left <= 0 ? 0 : static_cast<int>(std::min<long long>(left, 1 << 30));
}

sockaddr_in resolve(const std::string& host, unsigned short port) {
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int error = ::getaddrinfo(host.c_str(), nullptr, &hints, &found); error != 0) {
    unreachable(host, port, std::string("cannot resolve host: ").append(::gai_strerror(error)));
  }
  sockaddr_in address = *reinterpret_cast<const sockaddr_in*>(found->ai_addr);
  ::freeaddrinfo(found);
  address.sin_port = htons(port);
  return address;
}

// Waits for a non-blocking connect to finish; the error of the attempt, 0 on success, or
// ETIMEDOUT / ECANCELED.
int finish_connect(int fd, int wakeup_fd, Clock::time_point deadline) {
  pollfd waits[2] = {{fd, POLLOUT, 0}, {wakeup_fd, POLLIN, 0}};
  for (;;) {
    const int ready = ::poll(waits, 2, remaining_ms(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return errno;
    if (ready == 0) return ETIMEDOUT;
    if (waits[1].revents != 0) return ECANCELED;
    int error = 0;
    socklen_t size = sizeof error;
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size);
    return error;
  }
}

}  // namespace

WakeupSignal::WakeupSignal() : fd_(::eventfd(0, EFD_CLOEXEC | EFD_NONBLOCK)) {
  if (fd_ < 0) throw std::system_error(errno, std::generic_category(), "eventfd");
}

WakeupSignal::~WakeupSignal() {
  ::close(fd_);
}

void WakeupSignal::notify() {
  const std::uint64_t one = 1;
  [[maybe_unused]] const auto written = ::write(fd_, &one, sizeof one);
}

FleetConnection::FleetConnection(const std::string& host, unsigned short port,
                                 std::chrono::milliseconds timeout, const WakeupSignal& wakeup)
    : wakeup_fd_(wakeup.fd()), splitter_(api::LineLimits{kMaxServerLineBytes}) {
  const sockaddr_in address = resolve(host, port);
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd_ < 0) unreachable(host, port, std::strerror(errno));
  int error = 0;
  if (::connect(fd_, reinterpret_cast<const sockaddr*>(&address), sizeof address) != 0) {
    error = errno == EINPROGRESS ? finish_connect(fd_, wakeup_fd_, Clock::now() + timeout) : errno;
  }
  if (error != 0) {
    ::close(fd_);
    unreachable(host, port, error == ECANCELED ? "cancelled" : std::strerror(error));
  }
  // Blocking sends from here on, but never stuck forever behind a server that stopped reading.
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) & ~O_NONBLOCK);
  timeval send_timeout{};
  send_timeout.tv_sec = std::max<long>(1, static_cast<long>(timeout.count() / 1000));
  ::setsockopt(fd_, SOL_SOCKET, SO_SNDTIMEO, &send_timeout, sizeof send_timeout);
}

FleetConnection::~FleetConnection() {
  ::close(fd_);
}

bool FleetConnection::send_line(const std::string& line) {
  std::lock_guard lock(send_mutex_);
  std::size_t sent = 0;
  while (sent < line.size()) {
    const auto n = ::send(fd_, line.data() + sent, line.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<std::size_t>(n);
  }
  return true;
}

FleetConnection::ReadStatus FleetConnection::read_line(std::string& line,
                                                       Clock::time_point deadline) {
  for (;;) {
    while (next_frame_ < frames_.size()) {
      api::Frame& frame = frames_[next_frame_++];
      // An over-long line (over 1 GiB) cannot be a reply we can use: skip it.
      if (auto* text = std::get_if<std::string>(&frame)) {
        line = std::move(*text);
        return ReadStatus::line;
      }
    }
    frames_.clear();
    next_frame_ = 0;
    pollfd waits[2] = {{fd_, POLLIN, 0}, {wakeup_fd_, POLLIN, 0}};
    const int ready = ::poll(waits, 2, remaining_ms(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return ReadStatus::closed;
    if (waits[1].revents != 0) return ReadStatus::woken;
    if (ready == 0) return ReadStatus::timeout;
    char chunk[65536];
    const auto n = ::recv(fd_, chunk, sizeof chunk, 0);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return ReadStatus::closed;
    frames_ = splitter_.feed(std::string_view(chunk, static_cast<std::size_t>(n)));
  }
}

}  // namespace lf::clients
