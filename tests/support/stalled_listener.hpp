// A loopback TCP listener that never answers a connect, for connect-timeout tests: its accept
// queue (backlog 0) is filled by connections it never accepts, so Linux drops further SYNs and
// a client's connect waits as for a blackholed address, without depending on the network.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>

#include <optional>
#include <vector>

#include "clients/tcp_connect.hpp"

namespace lf::test {

// Binds `socket` to a free loopback port; its address (with the port), or none on failure.
inline std::optional<sockaddr_in> bind_to_loopback(int socket) {
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t size = sizeof address;
  if (::bind(socket, reinterpret_cast<sockaddr*>(&address), size) != 0 ||
      ::getsockname(socket, reinterpret_cast<sockaddr*>(&address), &size) != 0)
    return std::nullopt;
  return address;
}

class StalledListener {
 public:
  StalledListener() : listener_(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0)) {
    const std::optional<sockaddr_in> address = bind_to_loopback(listener_.get());
    if (!address || ::listen(listener_.get(), 0) != 0) return;
    port_ = ntohs(address->sin_port);
    // Connect until one attempt gets no answer: from then on the queue is full.
    for (int i = 0; i < 16 && !full_; ++i) full_ = !fill_once(*address);
  }

  unsigned short port() const { return port_; }
  // True when a connect to port() will get no answer.
  bool full() const { return full_; }

 private:
  // One non-blocking connect kept open; false if it got no answer within 200 ms.
  bool fill_once(const sockaddr_in& address) {
    clients::UniqueFd socket(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0));
    ::connect(socket.get(), reinterpret_cast<const sockaddr*>(&address), sizeof address);
    pollfd wait{socket.get(), POLLOUT, 0};
    const bool answered = ::poll(&wait, 1, 200) == 1;
    fillers_.push_back(std::move(socket));
    return answered;
  }

  clients::UniqueFd listener_;
  std::vector<clients::UniqueFd> fillers_;  // held open: they keep the accept queue full
  unsigned short port_ = 0;
  bool full_ = false;
};

}  // namespace lf::test
