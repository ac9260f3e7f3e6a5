// What FleetClient's reader thread hands to lf-missiond's loop (goal transitions, positions,
// obstacles, connection changes, dropped events), queued under a mutex and taken all at once.
#pragma once

#include <deque>
#include <mutex>
#include <string>
#include <utility>
#include <variant>

#include "clients/missiond/mission_types.hpp"

namespace lf::missions {

struct PositionUpdate {
  std::string robot;
  Vec3 position = Vec3::Zero();
  bool lost = false;
};

// An obstacle_changes upsert: the obstacle's centre (a cylinder's at z 0) and velocity.
struct ObstacleSeen {
  std::string id;
  Vec3 centre = Vec3::Zero();
  Vec3 velocity = Vec3::Zero();
};

struct ConnectionChange {
  bool up = false;
};

// The server discarded stream events (a "dropped" line): the fleet must be read again.
struct EventsDropped {};

using InboxItem =
    std::variant<GoalTransition, PositionUpdate, ObstacleSeen, ConnectionChange, EventsDropped>;

class EventInbox {
 public:
  void push(InboxItem item) {
    std::lock_guard lock(mutex_);
    items_.push_back(std::move(item));
  }
  // Everything queued so far, oldest first.
  std::deque<InboxItem> take() {
    std::lock_guard lock(mutex_);
    return std::exchange(items_, {});
  }

 private:
  std::mutex mutex_;
  std::deque<InboxItem> items_;
};

}  // namespace lf::missions
