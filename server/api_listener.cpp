#include "server/api_listener.hpp"

#include <memory>
#include <stdexcept>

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

ApiListener::ApiListener(asio::io_context& io, const std::string& address, unsigned short port,
                         RequestHandler handler, ConnectionRegistry& registry,
                         ConnectionLimits limits)
    : acceptor_(listening_acceptor(io, address, port, "listen")),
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
    if (error) {
      if (error != asio::error::operation_aborted) accept();
      return;
    }
    boost::system::error_code ignored;
    socket.set_option(tcp::no_delay(true), ignored);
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
