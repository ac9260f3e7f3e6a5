// Waits of end-to-end tests on a running lf-server, over its TCP API.
#pragma once

#include <chrono>
#include <functional>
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

// No robot has a goal any more (get_state gives none), within `patience`; `each` (if any) is
// shown every state polled.
inline bool wait_until_goals_done(clients::LineClient& client,
                                  std::chrono::steady_clock::duration patience,
                                  const std::function<void(const nlohmann::json&)>& each = {}) {
  const auto deadline = std::chrono::steady_clock::now() + patience;
  while (std::chrono::steady_clock::now() < deadline) {
    const nlohmann::json state = client.request({{"type", "get_state"}});
    if (each) each(state);
    bool active = false;
    for (const auto& robot : state["result"]["robots"]) active |= !robot["goal"].is_null();
    if (!active) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return false;
}

}  // namespace lf::test
