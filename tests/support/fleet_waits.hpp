// Waits of end-to-end tests on a running lf-server, over its TCP API.
#pragma once

#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "clients/line_client.hpp"

namespace lf::test {

// Every robot has reported a state (get_state gives each a position), within `patience`.
inline bool wait_until_seen(clients::LineClient& client,
                            std::chrono::steady_clock::duration patience) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  while (std::chrono::steady_clock::now() < deadline) {
    const nlohmann::json state = client.request({{"type", "get_state"}});
    bool seen = state.value("ok", false);
    for (const auto& robot : state["result"]["robots"]) seen &= !robot["position"].is_null();
    if (seen) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

}  // namespace lf::test
