// The TCP side of the API: accepts clients on the configured address (loopback by default) and
// adds each to the server's ConnectionRegistry, which fans stream events out.
#pragma once

#include <functional>
#include <string>

#include "server/asio.hpp"
#include "server/client_connection.hpp"
#include "server/connection_registry.hpp"

namespace lf::server {

class ApiListener {
 public:
  // Throws std::runtime_error naming the address when it cannot listen there.
  ApiListener(boost::asio::io_context& io, const std::string& address, unsigned short port,
              RequestHandler handler, ConnectionRegistry& registry, ConnectionLimits limits = {});
  unsigned short port() const;  // the bound port (useful with port 0)
  void stop();                  // no new clients

 private:
  void accept();

  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer retry_;  // after a failed accept
  RequestHandler handler_;
  ConnectionRegistry& registry_;
  ConnectionLimits limits_;
};

// After a failed accept (out of file descriptors, say): `accept_again` 100 ms later rather than at
// once, which would spin; nothing when the acceptor was closed. Logged on stderr.
void retry_accept(boost::asio::steady_timer& timer, const boost::system::error_code& error,
                  std::function<void()> accept_again);

// The clients the registry holds have reached limits.max_clients: the refusal, as one line.
bool at_client_limit(ConnectionRegistry& registry, const ConnectionLimits& limits);
std::string client_limit_message(const ConnectionLimits& limits);

// An acceptor listening on address:port; throws std::runtime_error naming `what` and the address.
boost::asio::ip::tcp::acceptor listening_acceptor(boost::asio::io_context& io,
                                                  const std::string& address, unsigned short port,
                                                  const std::string& what);

}  // namespace lf::server
