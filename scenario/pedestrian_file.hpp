// Scripted pedestrians from JSON: {"pedestrians": [{"id", "shape", "radius", "z", "waypoints",
// "speed", "max_acceleration"}]} (docs/fleet-sim.md), every field checked, errors naming it
// ("pedestrians[1].speed").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scenario/pedestrian_spec.hpp"
#include "world/shapes.hpp"

namespace lf::scenario {

// The limits of a pedestrian file's fields.
inline constexpr double kMaxPedestrianSpeed = 10;         // m/s
inline constexpr double kMaxPedestrianRadius = 10;        // m
inline constexpr double kMaxPedestrianAcceleration = 20;  // m/s^2
inline constexpr std::size_t kMaxPedestrianWaypoints = 1000;
inline constexpr double kPedestrianHeight =
    1.8;  // m, a cylinder's default z = [floor, floor + this]

// The pedestrians of `document`. Ids are obstacle ids of the TCP API (1 to 64 characters of A-Z
// a-z 0-9 _ . -) and unique; waypoints lie inside `workspace` in x and y (and z for spheres when
// it is not planar); the floor is its min z. Throws std::invalid_argument "FIELD: why".
std::vector<ScriptedObstacleSpec> parse_pedestrians(const nlohmann::json& document,
                                                    const world::Workspace& workspace);

// The same from a file; the message starts with the file's name ("p.json: pedestrians[1]...").
std::vector<ScriptedObstacleSpec> read_pedestrians_file(const std::string& path,
                                                        const world::Workspace& workspace);

// Whether `id` is a valid obstacle id of the TCP API.
bool valid_obstacle_id(const std::string& id);

}  // namespace lf::scenario
