#include "planner/io/instance_scenario.hpp"

#include "planner/step_dynamics.hpp"

namespace lf::planner {
namespace {

// The file's entry and the planner's obstacle have the same fields, either way round.
template <class To, class From>
To copy_moving_obstacle(const From& from) {
  To to;
  to.id = from.id;
  to.shape = from.shape;
  to.velocity = from.velocity;
  to.radius_growth = from.radius_growth;
  for (const auto& deficit : from.deficits) to.deficits.push_back({deficit.agent, deficit.metres});
  to.deficit_recovery = from.deficit_recovery;
  to.horizon = from.horizon;
  to.stops_after = from.stops_after;
  to.hedge = from.hedge;
  return to;
}

// The fields both have under the same names, either way round: all but max_acceleration, which
// the instance always has.
template <class To, class From>
To copy_common_fields(const From& from) {
  To to;
  to.workspace = from.workspace;
  to.obstacles = from.obstacles;
  to.octomap = from.octomap;
  to.agent_radius = from.agent_radius;
  to.target_radius = from.target_radius;
  to.travel_distance = from.travel_distance;
  for (const auto& agent : from.agents) {
    to.agents.push_back({agent.id, agent.start, agent.goal, agent.hold, agent.velocity,
                         agent.radius, agent.max_speed, agent.kind, agent.height});
  }
  for (const auto& moving : from.moving_obstacles) {
    to.moving_obstacles.push_back(
        copy_moving_obstacle<typename decltype(to.moving_obstacles)::value_type>(moving));
  }
  to.step_duration = from.step_duration;
  to.prediction_horizon = from.prediction_horizon;
  to.multirotor_max_acceleration = from.multirotor_max_acceleration;
  to.ground_max_acceleration = from.ground_max_acceleration;
  return to;
}

}  // namespace

Instance to_instance(const scenario::Scenario& scenario) {
  Instance instance = copy_common_fields<Instance>(scenario);
  // Plans a robot can fly by default: its kind's limit unless the file says otherwise.
  instance.max_acceleration =
      scenario.max_acceleration.value_or(default_max_acceleration(scenario.workspace.planar()));
  return instance;
}

scenario::Scenario to_scenario(const Instance& instance) {
  scenario::Scenario scenario = copy_common_fields<scenario::Scenario>(instance);
  scenario.max_acceleration = instance.max_acceleration;
  return scenario;
}

}  // namespace lf::planner
