// Seeded random "arena" scenarios for the benchmarks and the fleet load test: a box with
// full-height poles and agents whose starts and goals are sampled uniformly, clear of poles and of
// each other. bench/arena_instances.hpp confirms each with the planner's validator.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario.hpp"
#include "world/robot_body.hpp"

namespace lf::scenario {

// Robots of one kind, size and speed in a mixed arena.
struct RobotGroup {
  int count = 0;
  double radius = 0.2;
  double max_speed = 0;  // m/s; 0: the arena's travel_distance per step
  world::RobotKind kind = world::RobotKind::multirotor;
  double height = 0;  // m, a ground robot's top
  double z = 0;       // m, the plane a ground robot drives in
};

// Everything that defines one family of arena instances except the seed.
struct ArenaSpec {
  Vec3 size{6, 6, 2};  // workspace is [0,0,0]-[size]
  int poles = 5;
  double pole_radius = 0.2;
  double agent_radius = 0.2;
  double target_radius = 0.1;
  double travel_distance = 0.2;
  int agents = 8;
  // Rejection-sampling budget per start, goal or pole before giving up on the instance.
  int max_tries_per_point = 100000;
  // Keep starts and goals in the main connected region of free space. Random poles can wall off
  // pockets against the walls or each other; an agent sampled in one has no solution at all,
  // which would make a success target meaningless. The check is conservative (it may reject a
  // point behind a passage barely wider than 2r), never lenient.
  bool require_connected = true;
  // A mixed fleet: these groups, in order, instead of `agents` robots of agent_radius (their
  // counts must add up to `agents`). Empty: a uniform fleet.
  std::vector<RobotGroup> groups{};
};

// Either an arena or the reason there is none. Its max_acceleration is 0 (kinematic steps).
struct GeneratedArena {
  std::optional<Scenario> scenario;
  std::string error;
  bool ok() const { return scenario.has_value(); }
};

// Deterministic for a given (spec, seed) on one platform (std::uniform_real_distribution is not
// specified bit-for-bit across standard libraries).
GeneratedArena sample_arena(const ArenaSpec& spec, std::uint64_t seed);

// A portable 64-bit hash of (suite, n, index), so every benchmark instance has its own seed and
// changing one suite's parameters never reshuffles another's instances.
std::uint64_t instance_seed(std::string_view suite, int agents, int index);

// "a000", "a001", ...: zero-padded so ids sort in instance order up to 1000 agents.
std::string agent_id(int index);

}  // namespace lf::scenario
