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

}  // namespace

Instance to_instance(const scenario::Scenario& scenario) {
  Instance instance;
  instance.workspace = scenario.workspace;
  instance.obstacles = scenario.obstacles;
  instance.octomap = scenario.octomap;
  instance.agent_radius = scenario.agent_radius;
  instance.target_radius = scenario.target_radius;
  instance.travel_distance = scenario.travel_distance;
  for (const auto& agent : scenario.agents)
    instance.agents.push_back({agent.id, agent.start, agent.goal, agent.hold, agent.velocity});
  for (const auto& moving : scenario.moving_obstacles)
    instance.moving_obstacles.push_back(copy_moving_obstacle<MovingObstacle>(moving));
  instance.step_duration = scenario.step_duration;
  instance.prediction_horizon = scenario.prediction_horizon;
  // Plans a robot can fly by default: its kind's limit unless the file says otherwise.
  instance.max_acceleration =
      scenario.max_acceleration.value_or(default_max_acceleration(scenario.workspace.planar()));
  return instance;
}

scenario::Scenario to_scenario(const Instance& instance) {
  scenario::Scenario scenario;
  scenario.workspace = instance.workspace;
  scenario.obstacles = instance.obstacles;
  scenario.octomap = instance.octomap;
  scenario.agent_radius = instance.agent_radius;
  scenario.target_radius = instance.target_radius;
  scenario.travel_distance = instance.travel_distance;
  for (const AgentTask& agent : instance.agents)
    scenario.agents.push_back({agent.id, agent.start, agent.goal, agent.hold, agent.velocity});
  for (const MovingObstacle& moving : instance.moving_obstacles)
    scenario.moving_obstacles.push_back(
        copy_moving_obstacle<scenario::Scenario::MovingObstacle>(moving));
  scenario.step_duration = instance.step_duration;
  scenario.prediction_horizon = instance.prediction_horizon;
  scenario.max_acceleration = instance.max_acceleration;
  return scenario;
}

}  // namespace lf::planner
