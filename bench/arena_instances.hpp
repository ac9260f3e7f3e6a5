// The benchmarks' arena instances: scenario/arena_generator.hpp's seeded arenas as planner
// instances, each confirmed by the planner's independent validator.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "planner/instance.hpp"
#include "scenario/arena_generator.hpp"

namespace lf::bench {

using scenario::agent_id;
using scenario::ArenaSpec;
using scenario::instance_seed;

// Either an instance that passed validate_instance or the reason there is none.
struct GeneratedInstance {
  std::optional<planner::Instance> instance;
  std::string error;
  bool ok() const { return instance.has_value(); }
};

// Deterministic for a given (spec, seed) on one platform, as scenario::sample_arena is.
GeneratedInstance generate_arena(const ArenaSpec& spec, std::uint64_t seed);

// The fleet benchmarks' generated fleet (--robots): the arena of `spec` (by default the paper's
// 6x6x2 m one) with spec.agents robots and the acceleration limit a fleet file has by default, so
// that its plans can be flown. Throws std::runtime_error, naming --robots, when no such arena can
// be generated.
planner::Instance generate_fleet_arena(const ArenaSpec& spec, std::uint64_t seed);

}  // namespace lf::bench
