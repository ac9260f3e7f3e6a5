#include "server/api_listener.hpp"

#include <chrono>
#include <iostream>
#include <memory>
#include <stdexcept>

#include "fleet_api/api_reply.hpp"
#include "server/tcp_line_transport.hpp"

namespace lf::server {

namespace asio = boost::asio;
using asio::ip::tcp;

tcp::acceptor listening_acceptor(asio::io_context& io, const std::string& address,
                                 unsigned short port, const std::string& what) {
  tcp::acceptor acceptor(io);
  boost::system::error_code error;
  const auto ip = asio::ip::make_address(address, error);
  if (error) throw std::runtime_error(what + " address '" + address + "': " + error.message());
  const tcp::endpoint endpoint(ip, port);
  acceptor.open(endpoint.protocol(), error);
  if (!error) acceptor.set_option(tcp::acceptor::reuse_address(true), error);
  if (!error) acceptor.bind(endpoint, error);
  if (!error) acceptor.listen(asio::socket_base::max_listen_connections, error);
  if (error)
    throw std::runtime_error("cannot listen on " + address + ":" + std::to_string(port) + ": " +
                             error.message());
  return acceptor;
}

void retry_accept(asio::steady_timer& timer, const boost::system::error_code& error,
                  std::function<void()> accept_again) {
  if (error == asio::error::operation_aborted) return;
  std::cerr << "lf-server: cannot accept a client (" << error.message()
            << "); trying again in 100 ms\n";
  timer.expires_after(std::chrono::milliseconds(100));
  timer.async_wait([again = std::move(accept_again)](const boost::system::error_code& waited) {
    if (!waited) again();
  });
}

bool at_client_limit(ConnectionRegistry& registry, const ConnectionLimits& limits) {
  return registry.size() >= limits.max_clients;
}

std::string client_limit_message(const ConnectionLimits& limits) {
  return "connection: the server has " + std::to_string(limits.max_clients) +
         " clients, as many as it takes; retry later";
}

ApiListener::ApiListener(asio::io_context& io, const std::string& address, unsigned short port,
                         RequestHandler handler, ConnectionRegistry& registry,
                         ConnectionLimits limits)
    : acceptor_(listening_acceptor(io, address, port, "listen")),
      retry_(io),
      handler_(std::move(handler)),
      registry_(registry),
      limits_(limits) {
  accept();
}

unsigned short ApiListener::port() const {
  return acceptor_.local_endpoint().port();
}

void ApiListener::accept() {
  acceptor_.async_accept([this](boost::system::error_code error, tcp::socket socket) {
    if (error) return retry_accept(retry_, error, [this] { accept(); });
    boost::system::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);
    if (at_client_limit(registry_, limits_)) {
      // One line, written at once without waiting for the client (it may read nothing).
      const std::string line = api::error_reply(api::ApiError{api::ErrorCode::rate_limited,
                                                              client_limit_message(limits_),
                                                              std::nullopt, "connection"}) +
                               "\n";
      socket.non_blocking(true, ignored);
      socket.write_some(asio::buffer(line), ignored);
      socket.close(ignored);
      return accept();
    }
    auto connection = std::make_shared<ClientConnection>(
        std::make_unique<TcpLineTransport>(std::move(socket)), handler_, limits_);
    registry_.add(connection);
    connection->start();
    accept();
  });
}

void ApiListener::stop() {
  boost::system::error_code ignored;
  acceptor_.close(ignored);
}

}  // namespace lf::server
