// What the server picks up again after a restart (a clean stop or kill -9): the fleet's pending
// goals and the obstacles still live. Implements the read-back, in one consistent snapshot.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "storage/database.hpp"
#include "storage/records.hpp"

namespace lf::storage {

struct RestoredState {
  std::vector<GoalRecord> pending_goals{};  // queued and active, oldest first
  std::vector<ObstacleRecord>
      live_obstacles{};  // not removed, not expired at now_ms; by first report
  // The highest plan id stored (plans, and the historical evasion events' dashes), to continue
  // numbering.
  std::optional<std::uint64_t> last_plan_id{};
};

// Obstacles keep the shape and time they were last reported with: one with a velocity has moved
// by velocity * (now_ms - updated_ms) since.
RestoredState restore(Database& db, TimeMs now_ms);

}  // namespace lf::storage
