// Small fleet files (instance JSON) for the end-to-end tests of the server's clients.
// Two multirotors in an empty 4 x 4 x 2 m room, crossing each other's way.
#pragma once

namespace lf::test {

inline constexpr const char* kTwoMultirotorFleet = R"({
  "workspace": {"min": [0, 0, 0], "max": [4, 4, 2]},
  "obstacles": [],
  "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2,
  "agents": [
    {"id": "cf01", "start": [0.5, 0.5, 1.0], "goal": [3.5, 3.5, 1.0]},
    {"id": "cf02", "start": [3.5, 0.5, 1.0], "goal": [0.5, 3.5, 1.0]}
  ]
})";

}  // namespace lf::test
