// lf-history-server: the web view's history page, and get_history over TCP, for a mission
// history that no server is writing (an old database, a copy from a robot's day). Read-only: it
// answers hello and get_history with the same limits, roles and errors as lf-server
// (docs/api.md), and refuses every other request.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "fleet_api/api_access.hpp"
#include "server/api_listener.hpp"
#include "server/asio.hpp"
#include "server/connection_registry.hpp"
#include "server/http_listener.hpp"
#include "server/token_attempt_limiter.hpp"
#include "storage/history_reader.hpp"

namespace lf::server {

struct HistoryServerOptions {
  std::filesystem::path database;   // an existing mission history of this build's schema
  std::optional<HttpOptions> http;  // the page and the WebSocket API
  // The TCP API (lfctl history): address and port, when set.
  std::optional<std::pair<std::string, unsigned short>> listen;
  std::optional<api::AccessControl> access;  // none: open access
  TokenAttemptLimits token_attempts;
};

class HistoryServer {
 public:
  // Throws storage errors naming the file (not a mission history, another schema version) and
  // std::runtime_error naming an address it cannot listen on.
  explicit HistoryServer(HistoryServerOptions options);
  ~HistoryServer();
  HistoryServer(const HistoryServer&) = delete;
  HistoryServer& operator=(const HistoryServer&) = delete;

  std::optional<unsigned short> http_port() const;
  std::optional<unsigned short> tcp_port() const;
  void run();   // until stop()
  void stop();  // from any thread

 private:
  std::string handle(const api::ParsedRequest& request, ClientConnection& connection);

  HistoryServerOptions options_;
  api::AccessControl access_;
  TokenAttemptLimiter token_attempts_;
  storage::HistoryReader history_;
  boost::asio::io_context io_;
  ConnectionRegistry connections_;
  std::unique_ptr<HttpListener> http_;
  std::unique_ptr<ApiListener> tcp_;
};

}  // namespace lf::server
