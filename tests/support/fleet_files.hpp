// Small fleet files (instance JSON) for the end-to-end tests of the server's clients and the
// launcher: two multirotors in an empty room crossing each other's way; four robots at the
// corners of a pole.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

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

// Four multirotors holding at the corners of a 5 x 5 m room with a pole in the middle, for runs
// whose goals come from lf-missiond (lf-fleet, lf-bench-fleet).
inline constexpr const char* kFourCornerFleet = R"({
  "workspace": {"min": [0, 0, 0], "max": [5, 5, 2]},
  "obstacles": [{"type": "cylinder", "center": [2.5, 2.5], "radius": 0.2, "z": [0, 2]}],
  "agent_radius": 0.2, "target_radius": 0.1, "travel_distance": 0.2,
  "agents": [
    {"id": "cf01", "start": [0.6, 0.6, 1.0], "goal": [0.6, 0.6, 1.0]},
    {"id": "cf02", "start": [4.4, 0.6, 1.0], "goal": [4.4, 0.6, 1.0]},
    {"id": "cf03", "start": [4.4, 4.4, 1.0], "goal": [4.4, 4.4, 1.0]},
    {"id": "cf04", "start": [0.6, 4.4, 1.0], "goal": [0.6, 4.4, 1.0]}
  ]
})";

// Four robots at the corners of a 4 x 4 m box with a pole in the middle. Robot i starts at corner
// i and has corner i + goal_shift (of 4, counter-clockwise) as its goal: 0 holds, 2 crosses to
// the opposite corner. Multirotors (cf01...) at z = 1, or ground robots (rm01...) on the plane
// z = 0 when `planar`.
inline nlohmann::json square_fleet(int goal_shift = 0, bool planar = false) {
  const double corners[4][2] = {{0.5, 0.5}, {3.5, 0.5}, {3.5, 3.5}, {0.5, 3.5}};
  const double z = planar ? 0.0 : 1.0;
  nlohmann::json agents = nlohmann::json::array();
  for (int i = 0; i < 4; ++i) {
    const auto& start = corners[i];
    const auto& goal = corners[(i + goal_shift) % 4];
    agents.push_back({{"id", std::string(planar ? "rm0" : "cf0").append(std::to_string(i + 1))},
                      {"start", {start[0], start[1], z}},
                      {"goal", {goal[0], goal[1], z}}});
  }
  return {{"workspace", {{"min", {0, 0, 0}}, {"max", {4, 4, planar ? 0 : 2}}}},
          {"obstacles",
           {{{"type", "cylinder"}, {"center", {2.0, 2.0}}, {"radius", 0.2}, {"z", {0, 2}}}}},
          {"agent_radius", 0.2},
          {"target_radius", 0.1},
          {"travel_distance", 0.2},
          {"agents", agents}};
}

}  // namespace lf::test
