#include "clients/fleet_connection.hpp"

#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <system_error>

#include "clients/fleet_errors.hpp"

namespace lf::clients {
namespace {

using Clock = std::chrono::steady_clock;

// The server's own lines are not bound by the 1 MiB request limit (docs/api.md, transport).
constexpr std::size_t kMaxServerLineBytes = std::size_t{1} << 30;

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
  TcpConnection connection = connect_tcp(host, port, timeout, wakeup_fd_);
  if (!connection.socket.valid()) unreachable(host, port, connection.error);
  socket_ = std::move(connection.socket);
  // Blocking sends, but never stuck forever behind a server that stopped reading.
  timeval send_timeout{};
  send_timeout.tv_sec = std::max<long>(1, static_cast<long>(timeout.count() / 1000));
  ::setsockopt(socket_.get(), SOL_SOCKET, SO_SNDTIMEO, &send_timeout, sizeof send_timeout);
}

bool FleetConnection::send_line(const std::string& line) {
  std::lock_guard lock(send_mutex_);
  std::size_t sent = 0;
  while (sent < line.size()) {
    const auto n = ::send(socket_.get(), line.data() + sent, line.size() - sent, MSG_NOSIGNAL);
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
    pollfd waits[2] = {{socket_.get(), POLLIN, 0}, {wakeup_fd_, POLLIN, 0}};
    const int ready = ::poll(waits, 2, remaining_ms(deadline));
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return ReadStatus::closed;
    if (waits[1].revents != 0) return ReadStatus::woken;
    if (ready == 0) return ReadStatus::timeout;
    char chunk[65536];
    const auto n = ::recv(socket_.get(), chunk, sizeof chunk, 0);
    if (n < 0 && (errno == EINTR || errno == EAGAIN)) continue;
    if (n <= 0) return ReadStatus::closed;
    frames_ = splitter_.feed(std::string_view(chunk, static_cast<std::size_t>(n)));
  }
}

}  // namespace lf::clients
