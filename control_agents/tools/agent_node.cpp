#include "control_agents/tools/agent_node.hpp"

#include <iostream>
#include <sstream>

#include "base/fleet_clock.hpp"

namespace lf::control {
namespace {

using Clock = std::chrono::steady_clock;

// Lock-step waits for poses this long at a time, so stop signals and the duration are noticed.
constexpr auto kLockstepPoll = std::chrono::milliseconds(20);
// While no pose comes, every robot's state goes out this often (wall clock).
constexpr auto kLockstepHeartbeat = std::chrono::milliseconds(100);

Clock::time_point end_of_run(const AgentNodeOptions& options) {
  if (!options.duration_s) return Clock::time_point::max();
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(
                            std::chrono::duration<double>(*options.duration_s));
}

}  // namespace

AgentNode::AgentNode(const AgentNodeOptions& options)
    : options_(options),
      team_(options.robots, options.multirotor, options.ground, options.team),
      participant_(options.domain),
      poses_(participant_),
      plans_(participant_),
      commands_(participant_),
      states_(participant_),
      others_(participant_),
      heartbeats_(participant_) {
  if (options.world) team_.set_static_world(*options.world);
}

void AgentNode::log(const std::string& line) const {
  if (!options_.quiet) std::cerr << "lf-agent: " << line << '\n';
}

AgentRunStats AgentNode::run(base::StopSignals& stop) {
  std::ostringstream mode;
  mode << team_.size() << " robots on domain " << options_.domain.domain_id << " ("
       << dds::describe_network(options_.domain) << "), "
       << (options_.lockstep ? "lock-step on pose stamps" : "real time") << ", loop "
       << options_.rate_hz << " Hz";
  log(mode.str());
  const Clock::time_point start = Clock::now();
  if (options_.lockstep) {
    run_lockstep(stop, end_of_run(options_));
  } else {
    run_realtime(stop, end_of_run(options_));
  }
  stats_.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  return stats_;
}

// Every period of the fleet clock: take the poses and plans that came, step every robot at now.
void AgentNode::run_realtime(base::StopSignals& stop, Clock::time_point end) {
  const auto period = std::chrono::duration_cast<std::chrono::nanoseconds>(
      std::chrono::duration<double>(1.0 / options_.rate_hz));
  auto next = Clock::now();
  while (Clock::now() < end) {
    next += period;
    if (stop.wait_for(next - Clock::now())) return;
    if (Clock::now() > next + 5 * period) next = Clock::now();  // fell behind: do not race
    const fleet::TimeNs now = base::fleet_clock_now();
    take_surroundings(now);
    take_plans(now);
    std::vector<fleet::Pose> poses = poses_.take();
    stats_.poses += poses.size();
    team_.on_poses(poses);
    team_.step_all(now, out_);
    publish();
  }
}

// Each new pose steps its robot at the pose's stamp; plans are taken first, so a plan that came
// before a pose is in effect for it.
void AgentNode::run_lockstep(base::StopSignals& stop, Clock::time_point end) {
  Clock::time_point last_heartbeat = Clock::now();
  while (Clock::now() < end && !stop.requested()) {
    if (!poses_.wait_for_data(kLockstepPoll)) {
      take_plans(team_.clock().value_or(0));
      // Simulated time stands still (the simulator is not up yet, or waits for plans before its
      // first poses): every robot's state now and then, so that it hears which plans we follow.
      if (Clock::now() - last_heartbeat >= kLockstepHeartbeat) {
        team_.report_all(team_.clock().value_or(0), out_);
        last_heartbeat = Clock::now();
      }
      publish();
      continue;
    }
    take_surroundings(team_.clock().value_or(0));
    take_plans(team_.clock().value_or(0));
    std::vector<fleet::Pose> poses = poses_.take();
    stats_.poses += poses.size();
    team_.on_poses_lockstep(poses, out_);
    publish();
  }
}

void AgentNode::take_plans(fleet::TimeNs now) {
  const std::vector<fleet::PlanMessage> plans = plans_.take();
  if (plans.empty()) return;
  team_.on_plans(plans, now, out_);
}

void AgentNode::take_surroundings(fleet::TimeNs now) {
  team_.on_robot_states(others_.take(), now);
  // The server stamps its heartbeats on the fleet clock in real time, also beside lock-step.
  team_.on_heartbeats(heartbeats_.take(), now, base::fleet_clock_now());
  team_.check_server(now, out_);
}

void AgentNode::publish() {
  for (const fleet::Command& command : out_.commands) commands_.write(command);
  for (const fleet::RobotState& state : out_.states) states_.write(state);
  // One control tick's commands and states, sent together when lf-agent batches its writes.
  commands_.flush();
  states_.flush();
  for (const std::string& note : out_.notes) log(note);
  stats_.steps += out_.commands.size();
  for (const std::string& rejection : poses_.take_rejections()) {
    ++stats_.rejected;
    log(std::string("pose dropped: ").append(rejection));
  }
  for (const std::string& rejection : plans_.take_rejections()) {
    ++stats_.rejected;
    log(std::string("plan dropped: ").append(rejection));
  }
  for (const std::string& rejection : others_.take_rejections()) {
    ++stats_.rejected;
    log(std::string("robot state dropped: ").append(rejection));
  }
  for (const std::string& rejection : heartbeats_.take_rejections()) {
    ++stats_.rejected;
    log(std::string("heartbeat dropped: ").append(rejection));
  }
  out_.clear();
}

}  // namespace lf::control
