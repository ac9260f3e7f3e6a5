#include "bench/arena_instances.hpp"

#include <utility>

#include "planner/io/instance_scenario.hpp"
#include "planner/validator/validator.hpp"

namespace lf::bench {

GeneratedInstance generate_arena(const ArenaSpec& spec, std::uint64_t seed) {
  scenario::GeneratedArena arena = scenario::sample_arena(spec, seed);
  if (!arena.ok()) return {std::nullopt, std::move(arena.error)};
  planner::Instance instance = planner::to_instance(*arena.scenario);
  // The generator's own checks are meant to imply validity; the independent validator confirms.
  if (const auto report = planner::validate_instance(instance); !report.ok())
    return {std::nullopt, "generated instance fails validate_instance: " + report.summary()};
  return {std::move(instance), {}};
}

}  // namespace lf::bench
