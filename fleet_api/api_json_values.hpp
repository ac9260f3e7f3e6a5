// JSON forms of the values the API shares between requests, replies and events.
// Implements points as [x, y, z], shapes as {"type", ...}, and the one-line dump of a message.
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <string>

#include "fleet_api/api_shapes.hpp"

namespace lf::api {

nlohmann::ordered_json to_json(const Eigen::Vector3d& point);
nlohmann::ordered_json to_json(const Eigen::Vector2d& point);
// {"type": "sphere", "center", "radius"} | {"type": "cylinder", "center", "radius", "z"} |
// {"type": "box", "min", "max"}.
nlohmann::ordered_json to_json(const ObstacleShape& shape);

// One line of compact JSON: no newline inside (strings escape theirs) nor at the end; invalid
// UTF-8 in strings is replaced by U+FFFD rather than failing.
std::string dump_line(const nlohmann::ordered_json& message);

}  // namespace lf::api
