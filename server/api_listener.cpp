#include "server/api_listener.hpp"

#include <stdexcept>

namespace lf::server {

namespace asio = boost::asio;
using asio::ip::tcp;

ApiListener::ApiListener(asio::io_context& io, const std::string& address, unsigned short port,
                         RequestHandler handler, ConnectionLimits limits)
    : acceptor_(io), handler_(std::move(handler)), limits_(limits) {
  boost::system::error_code error;
  const auto ip = asio::ip::make_address(address, error);
  if (error) throw std::runtime_error("listen address '" + address + "': " + error.message());
  const tcp::endpoint endpoint(ip, port);
  acceptor_.open(endpoint.protocol(), error);
  if (!error) acceptor_.set_option(tcp::acceptor::reuse_address(true), error);
  if (!error) acceptor_.bind(endpoint, error);
  if (!error) acceptor_.listen(asio::socket_base::max_listen_connections, error);
  if (error)
    throw std::runtime_error("cannot listen on " + address + ":" + std::to_string(port) + ": " +
                             error.message());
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
    auto connection = std::make_shared<ClientConnection>(std::move(socket), handler_, limits_);
    {
      std::lock_guard lock(mutex_);
      std::erase_if(connections_, [](const auto& weak) { return weak.expired(); });
      connections_.push_back(connection);
    }
    connection->start();
    accept();
  });
}

void ApiListener::broadcast(api::Stream stream, const std::optional<std::string>& robot,
                            const nlohmann::ordered_json& data) {
  std::shared_ptr<const nlohmann::ordered_json> shared;  // one copy for every subscriber
  std::lock_guard lock(mutex_);
  for (const auto& weak : connections_) {
    auto connection = weak.lock();
    if (!connection || !connection->wants(stream)) continue;
    if (!shared) shared = std::make_shared<const nlohmann::ordered_json>(data);
    connection->deliver(stream, robot, shared);
  }
}

std::size_t ApiListener::connections() {
  std::lock_guard lock(mutex_);
  std::erase_if(connections_, [](const auto& weak) { return weak.expired(); });
  return connections_.size();
}

void ApiListener::stop() {
  boost::system::error_code ignored;
  acceptor_.close(ignored);
  std::lock_guard lock(mutex_);
  for (const auto& weak : connections_) {
    if (auto connection = weak.lock()) connection->close();
  }
}

}  // namespace lf::server
