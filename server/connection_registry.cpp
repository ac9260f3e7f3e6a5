#include "server/connection_registry.hpp"

namespace lf::server {

void ConnectionRegistry::add(const std::shared_ptr<ClientConnection>& connection) {
  std::lock_guard lock(mutex_);
  std::erase_if(connections_, [](const auto& weak) { return weak.expired(); });
  connections_.push_back(connection);
}

void ConnectionRegistry::broadcast(api::Stream stream, const std::optional<std::string>& robot,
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

std::size_t ConnectionRegistry::size() {
  std::lock_guard lock(mutex_);
  std::erase_if(connections_, [](const auto& weak) { return weak.expired(); });
  return connections_.size();
}

void ConnectionRegistry::close_all() {
  std::lock_guard lock(mutex_);
  for (const auto& weak : connections_) {
    if (auto connection = weak.lock()) connection->close();
  }
}

}  // namespace lf::server
