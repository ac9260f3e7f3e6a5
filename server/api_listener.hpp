// The TCP side of the API: accepts clients on the configured address (loopback by default) and
// fans stream events out to every connection that subscribed.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "server/asio.hpp"
#include "server/client_connection.hpp"

namespace lf::server {

class ApiListener {
 public:
  // Throws std::runtime_error naming the address when it cannot listen there.
  ApiListener(boost::asio::io_context& io, const std::string& address, unsigned short port,
              RequestHandler handler, ConnectionLimits limits = {});
  unsigned short port() const;  // the bound port (useful with port 0)
  // Thread-safe.
  void broadcast(api::Stream stream, const std::optional<std::string>& robot,
                 const nlohmann::ordered_json& data);
  std::size_t connections();
  void stop();

 private:
  void accept();

  boost::asio::ip::tcp::acceptor acceptor_;
  RequestHandler handler_;
  ConnectionLimits limits_;
  std::mutex mutex_;
  std::vector<std::weak_ptr<ClientConnection>> connections_;
};

}  // namespace lf::server
