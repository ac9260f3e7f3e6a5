// The web view's side of lf-server (`--http ADDR:PORT`): serves the page's static files from the
// web root over HTTP, and takes WebSocket upgrades on /api as API clients that speak the TCP API's
// JSON lines, one per message, with the same limits, roles and errors (docs/api.md). Built on
// Boost.Beast.
#pragma once

#include <filesystem>
#include <string>

#include "server/api_listener.hpp"
#include "server/asio.hpp"
#include "server/client_connection.hpp"
#include "server/connection_registry.hpp"

namespace lf::server {

struct HttpOptions {
  std::string address = "127.0.0.1";
  unsigned short port = 0;  // 0: any free port
  std::filesystem::path web_root;
};

class HttpListener {
 public:
  // Throws std::runtime_error naming the address when it cannot listen there.
  HttpListener(boost::asio::io_context& io, HttpOptions options, RequestHandler handler,
               ConnectionRegistry& registry, ConnectionLimits limits = {});
  unsigned short port() const;
  void stop();  // no new clients

 private:
  void accept();

  boost::asio::io_context& io_;
  HttpOptions options_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer retry_;  // after a failed accept
  RequestHandler handler_;
  ConnectionRegistry& registry_;
  ConnectionLimits limits_;
};

// A browser's WebSocket from another site must not reach the API (cross-site WebSocket
// hijacking): the Origin, when there is one, must be this server's own, "http://" + Host.
bool same_origin(std::string_view origin, std::string_view host);

}  // namespace lf::server
