#include "control_agents/tools/agent_team.hpp"

#include <algorithm>
#include <stdexcept>

#include "fleet_api/state_plausibility.hpp"

namespace lf::control {
namespace {

// A sample stamped more than a second after the team's clock (`now`, 0 while unknown) is refused:
// a future stamp would outrank every real sample after it.
bool stamped_ahead(fleet::TimeNs stamp, fleet::TimeNs now) {
  constexpr fleet::TimeNs kMaxStampLead = 1'000'000'000;
  return now > 0 && stamp > now + kMaxStampLead;
}

// A step is due once the loop period has (nearly) passed: pose stamps are quantised to the
// simulator's physics step, so an exact comparison would skip steps by a nanosecond.
bool step_due(std::optional<fleet::TimeNs> last_step, fleet::TimeNs now, fleet::TimeNs period) {
  return !last_step || now - *last_step >= period - period / 10;
}

fleet::TimeNs period_of(double rate_hz) {
  return fleet::nanoseconds(1.0 / rate_hz);
}

}  // namespace

void TeamOutput::clear() {
  commands.clear();
  states.clear();
  notes.clear();
}

AgentTeam::AgentTeam(const std::vector<TeamRobot>& robots, AgentParameters multirotor,
                     AgentParameters ground, const TeamOptions& options)
    : options_(options) {
  if (!(options.state_rate_hz > 0)) throw std::invalid_argument("state rate must be positive");
  if (!(options.lost_after > 0)) throw std::invalid_argument("lost_after must be positive");
  if (!(options.server_timeout > 0)) throw std::invalid_argument("server timeout must be positive");
  state_period_ = period_of(options.state_rate_hz);
  multirotor.kind = fleet::RobotKind::multirotor;
  ground.kind = fleet::RobotKind::ground;
  members_.reserve(robots.size());
  for (const TeamRobot& robot : robots) {
    if (!index_.emplace(robot.id, members_.size()).second) {
      throw std::invalid_argument(std::string("robot id '").append(robot.id).append("' repeats"));
    }
    AgentParameters parameters = robot.kind == fleet::RobotKind::multirotor ? multirotor : ground;
    if (robot.radius) parameters.radius = *robot.radius;
    if (robot.max_speed) parameters.safety.max_speed = *robot.max_speed;
    members_.emplace_back(ControlAgent(robot.id, parameters), period_of(parameters.loop_rate_hz));
  }
  world_.scene = SafetyScene({.person_acceleration = multirotor.safety.person_acceleration});
}

const AgentParameters* AgentTeam::parameters_of(const std::string& robot) const {
  const auto found = index_.find(robot);
  return found == index_.end() ? nullptr : &members_[found->second].agent.parameters();
}

void AgentTeam::set_static_world(const scenario::Scenario& world) {
  double range = 0;
  for (const Member& member : members_)
    range = std::max(range, member.agent.parameters().safety.range);
  world_.statics = std::make_unique<StaticSurroundings>(world.workspace, world.obstacles,
                                                        world.octomap.get(), range);
  for (const scenario::Scenario::Agent& agent : world.agents)
    world_.radii[agent.id] = agent.radius.value_or(world.agent_radius);
}

void AgentTeam::on_robot_states(const std::vector<fleet::RobotState>& states, fleet::TimeNs now) {
  for (const fleet::RobotState& state : states) {
    if (find(state.robot) != nullptr) continue;
    if (fleet::implausible(state)) continue;
    if (stamped_ahead(state.stamp, now)) continue;
    auto [at, added] = world_.remote_index.emplace(state.robot, world_.remote.size());
    if (added) world_.remote.emplace_back();
    NeighbourState& n = world_.remote[at->second];
    if (!added && state.stamp < n.stamp) continue;  // an older state, reordered
    // A robot of another team is taken to be like ours, of its own radius when the fleet file
    // gives it.
    const AgentParameters& like =
        members_.empty() ? AgentParameters{} : members_[0].agent.parameters();
    const auto known = world_.radii.find(state.robot);
    n = {state.robot,
         state.stamp,
         state.position,
         state.velocity,
         known == world_.radii.end() ? like.radius : known->second,
         like.safety.braking,
         like.safety.horizontal_limit,
         state.position_uncertainty};
  }
}

void AgentTeam::on_heartbeats(const std::vector<fleet::ServerHeartbeat>& beats, fleet::TimeNs now,
                              std::optional<fleet::TimeNs> wall_now) {
  const fleet::TimeNs stamp_clock = wall_now.value_or(now);
  const fleet::ServerHeartbeat* newest = nullptr;
  for (const fleet::ServerHeartbeat& beat : beats)
    if (!stamped_ahead(beat.stamp, stamp_clock) && (!newest || beat.stamp > newest->stamp))
      newest = &beat;
  if (!newest) return;
  world_.obstacles = newest->obstacles;
  last_heartbeat_ = now;
}

void AgentTeam::check_server(fleet::TimeNs now, TeamOutput& out) {
  if (!last_heartbeat_) return;
  const double silent_for = fleet::seconds(now - *last_heartbeat_);
  if (!server_silent_ && silent_for > options_.server_timeout) {
    // The still obstacles stay. The people go: braking at the full rate is already the quickest
    // stop that passive safety asks for, and barriers around guesses of where they went since
    // would push a stopping robot away from nothing (into people nobody reports any more).
    server_silent_ = true;
    std::erase_if(world_.obstacles, taken_for_person);
    for (Member& member : members_) member.agent.on_server_silent(now);
    out.notes.push_back(std::string("no server heartbeat for ")
                            .append(std::to_string(silent_for))
                            .append(" s: every robot stops (failsafe)"));
  } else if (server_silent_ && silent_for <= options_.server_timeout) {
    server_silent_ = false;
    for (Member& member : members_) member.agent.on_server_heard();
    out.notes.push_back("the server's heartbeat is back: waiting for its plans");
  }
}

const NeighbourState& AgentTeam::seen_at(Member& member, fleet::TimeNs now) {
  if (!member.seen || member.seen->stamp != now) {
    const fleet::RobotState state = member.agent.state(now);
    const AgentParameters& p = member.agent.parameters();
    member.seen = NeighbourState{state.robot,
                                 now,
                                 state.position,
                                 state.velocity,
                                 p.radius,
                                 p.safety.braking,
                                 0,
                                 state.position_uncertainty};
  }
  return *member.seen;
}

std::span<const SafetyObject> AgentTeam::surroundings(Member& member, fleet::TimeNs now) {
  const ControlAgent& agent = member.agent;
  const Eigen::Vector3d position = seen_at(member, now).position;
  world_.neighbours = world_.remote;
  for (Member& other : members_)
    if (&other != &member && other.newest_pose) world_.neighbours.push_back(seen_at(other, now));
  const double radius = agent.parameters().radius;
  world_.static_objects.clear();
  // A ground robot stands on the floor (its centre within its radius of it in a 3-D workspace):
  // only a multirotor in flight keeps clear of it.
  const bool flies = agent.parameters().kind == fleet::RobotKind::multirotor;
  if (world_.statics)
    world_.statics->near(position, radius, flies && !agent.landing(), world_.static_objects);
  return world_.scene.build(agent.robot(), position, radius, now, world_.neighbours,
                            world_.obstacles, world_.static_objects);
}

AgentTeam::Member* AgentTeam::find(const std::string& robot) {
  const auto found = index_.find(robot);
  return found == index_.end() ? nullptr : &members_[found->second];
}

void AgentTeam::on_plans(const std::vector<fleet::PlanMessage>& plans, fleet::TimeNs now,
                         TeamOutput& out) {
  for (const fleet::PlanMessage& plan : plans) {
    Member* member = find(plan.robot);
    if (member == nullptr) continue;
    const PlanDecision decision = member->agent.on_plan(plan);
    const std::string what =
        std::string(plan.robot).append(": plan ").append(std::to_string(plan.plan_id));
    if (!decision.accepted) {
      out.notes.push_back(std::string(what).append(" ignored: ").append(decision.reason));
    } else if (!decision.reason.empty()) {
      out.notes.push_back(std::string(plan.robot).append(": ").append(decision.reason));
    }
    report_if_due(*member, member->last_step.value_or(now), out);
  }
}

void AgentTeam::on_poses(const std::vector<fleet::Pose>& poses) {
  for (const fleet::Pose& pose : poses) {
    Member* member = find(pose.robot);
    if (member == nullptr || !member->agent.on_pose(pose)) continue;
    member->seen.reset();
    member->newest_pose = std::max(member->newest_pose.value_or(pose.stamp), pose.stamp);
  }
}

void AgentTeam::step_all(fleet::TimeNs now, TeamOutput& out) {
  for (Member& member : members_) {
    if (member.newest_pose) {
      step(member, now, out);
    } else if (!member.next_state || now >= *member.next_state) {
      report(member, now, out);
    }
  }
}

void AgentTeam::on_poses_lockstep(const std::vector<fleet::Pose>& poses, TeamOutput& out) {
  for (const fleet::Pose& pose : poses) {
    Member* member = find(pose.robot);
    if (member == nullptr) continue;
    clock_ = std::max(clock_.value_or(pose.stamp), pose.stamp);
    if (member->newest_pose && pose.stamp <= *member->newest_pose) {
      // A retransmission: the simulator missed the command, or waits to hear the state.
      if (member->last_sent) out.commands.push_back(*member->last_sent);
      report(*member, member->last_step.value_or(pose.stamp), out);
      continue;
    }
    if (!member->agent.on_pose(pose)) continue;
    member->seen.reset();
    member->newest_pose = pose.stamp;
    answer_pose(*member, pose.stamp, out);
  }
  step_lost_robots(out);
}

void AgentTeam::answer_pose(Member& member, fleet::TimeNs stamp, TeamOutput& out) {
  if (step_due(member.last_step, stamp, member.period)) {
    step(member, stamp, out);
    return;
  }
  fleet::Command held = *member.last_sent;  // set by every step
  held.stamp = stamp;
  send(member, std::move(held), out);
  report_if_due(member, stamp, out);
}

void AgentTeam::step_lost_robots(TeamOutput& out) {
  if (!clock_) return;
  const fleet::TimeNs lost_after = fleet::nanoseconds(options_.lost_after);
  for (Member& member : members_) {
    if (!member.newest_pose) {
      if (!member.next_state || *clock_ >= *member.next_state) report(member, *clock_, out);
    } else if (*clock_ - *member.newest_pose > lost_after &&
               step_due(member.last_step, *clock_, member.period)) {
      step(member, *clock_, out);
    }
  }
}

void AgentTeam::step(Member& member, fleet::TimeNs now, TeamOutput& out) {
  member.last_step = now;
  send(member, member.agent.step(now, surroundings(member, now)), out);
  report_if_due(member, now, out);
}

void AgentTeam::send(Member& member, fleet::Command command, TeamOutput& out) {
  member.last_sent = command;
  out.commands.push_back(std::move(command));
}

void AgentTeam::report_if_due(Member& member, fleet::TimeNs now, TeamOutput& out) {
  const fleet::RobotState state = member.agent.state(now);
  const bool changed = !member.reported || state.status != member.reported_status ||
                       state.plan_id != member.reported_plan;
  if (!changed && member.next_state && now < *member.next_state) return;
  member.reported = true;
  member.reported_status = state.status;
  member.reported_plan = state.plan_id;
  member.next_state = now + state_period_;
  out.states.push_back(state);
}

void AgentTeam::report(Member& member, fleet::TimeNs now, TeamOutput& out) {
  member.next_state.reset();
  member.reported = false;
  report_if_due(member, now, out);
}

void AgentTeam::report_all(fleet::TimeNs now, TeamOutput& out) {
  for (Member& member : members_) report(member, member.last_step.value_or(now), out);
}

}  // namespace lf::control
