// The reported obstacles as the server's heartbeat carries them to the agents: the live ones,
// each where and when it was reported (fleet::ObstacleState), and which go first past the bound.
#pragma once

#include <cstddef>
#include <optional>
#include <vector>

#include "fleet_api/robot_messages.hpp"
#include "server/fleet_model.hpp"

namespace lf::server {

struct HeartbeatObstacles {
  std::vector<fleet::ObstacleState> carried;  // at most the bound
  std::size_t live = 0;                       // live obstacles, carried or not
  std::optional<TimeMs> next_expiry;          // the soonest expires_ms of the live ones
};

// The obstacles of `reported` that are live at `now` (no expires_ms, or one after now): the
// housekeeper removes expired ones up to 100 ms late, the heartbeat must not carry them that long.
// Past `bound`, moving ones (people) go first: they are what the agents' safety filter is for,
// while a static one stays where the plans keep clear of it. Then by id, so that the same ones
// are left out from one heartbeat to the next rather than a different few each time.
HeartbeatObstacles heartbeat_obstacles(const std::vector<ReportedObstacle>& reported, TimeMs now,
                                       std::size_t bound);

// One reported obstacle as of its report: stamp the report's time in ns, centre where it was then.
// Cylinders get centre z midway up and velocity z 0 (the server ignores it); boxes their centre
// and half extents. Radii and half extents beyond the wire's bound (lf_dds_OBSTACLE_MAX_EXTENT,
// 10 km) are sent at the bound: the API takes any finite size, and such a one covers any arena.
fleet::ObstacleState obstacle_state(const ReportedObstacle& obstacle);

}  // namespace lf::server
