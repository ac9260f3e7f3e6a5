#include "bench/arena_instances.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include "planner/io/instance_scenario.hpp"
#include "planner/step_dynamics.hpp"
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

planner::Instance generate_fleet_arena(const ArenaSpec& spec, std::uint64_t seed) {
  const GeneratedInstance generated = generate_arena(spec, seed);
  if (!generated.ok())
    throw std::runtime_error(std::string("--robots: cannot generate an arena of ")
                                 .append(std::to_string(spec.agents))
                                 .append(" robots: ")
                                 .append(generated.error));
  // A fleet file's default: plans its robots can fly (docs/instance-format.md).
  planner::Instance fleet = *generated.instance;
  fleet.max_acceleration = planner::default_max_acceleration(fleet.workspace.planar());
  return fleet;
}

}  // namespace lf::bench
