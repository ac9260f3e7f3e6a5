// Obstacle shapes as JSON: how the obstacles table stores their parameters (kind in its own column,
// parameters in `geometry`). Implements both directions, with errors that name the field.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "storage/records.hpp"

namespace lf::storage {

// sphere: {"center": [x, y, z], "radius": r}; cylinder: {"center": [x, y], "radius": r,
// "z_min": a, "z_max": b}; box: {"min": [x, y, z], "max": [x, y, z]}.
nlohmann::json shape_parameters(const ObstacleShape& shape);

// The inverse, for `kind` "sphere", "cylinder" or "box". Throws InvalidRecord naming
// `field`.<member> for an unknown kind or a missing, mistyped or invalid parameter.
ObstacleShape shape_from_parameters(std::string_view kind, const nlohmann::json& parameters,
                                    const std::string& field = "obstacle.shape");

}  // namespace lf::storage
