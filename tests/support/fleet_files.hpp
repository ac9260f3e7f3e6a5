// Small fleet files (instance JSON) for the end-to-end tests of the server's clients.
// Two multirotors in an empty room crossing each other's way; four at the corners of a pole.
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

// Four multirotors at the corners of a 4 x 4 x 2 m box with a pole in the middle, each starting
// at its own corner and with that as its goal.
inline nlohmann::json square_fleet() {
  const double corners[4][2] = {{0.5, 0.5}, {3.5, 0.5}, {3.5, 3.5}, {0.5, 3.5}};
  nlohmann::json agents = nlohmann::json::array();
  for (int i = 0; i < 4; ++i)
    agents.push_back({{"id", std::string("cf0").append(std::to_string(i + 1))},
                      {"start", {corners[i][0], corners[i][1], 1.0}},
                      {"goal", {corners[i][0], corners[i][1], 1.0}}});
  return {{"workspace", {{"min", {0, 0, 0}}, {"max", {4, 4, 2}}}},
          {"obstacles",
           {{{"type", "cylinder"}, {"center", {2.0, 2.0}}, {"radius", 0.2}, {"z", {0, 2}}}}},
          {"agent_radius", 0.2},
          {"target_radius", 0.1},
          {"travel_distance", 0.2},
          {"agents", agents}};
}

}  // namespace lf::test
