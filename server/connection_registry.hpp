// Every API client the server has, over TCP (ApiListener) and WebSocket (HttpListener), in one
// place: stream events fan out from here to each connection that subscribed.
#pragma once

#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/client_connection.hpp"

namespace lf::server {

class ConnectionRegistry {
 public:
  // Thread-safe, all of them.
  void add(const std::shared_ptr<ClientConnection>& connection);
  void broadcast(api::Stream stream, const std::optional<std::string>& robot,
                 const nlohmann::ordered_json& data);
  std::size_t size();
  void close_all();

 private:
  std::mutex mutex_;
  std::vector<std::weak_ptr<ClientConnection>> connections_;
};

}  // namespace lf::server
