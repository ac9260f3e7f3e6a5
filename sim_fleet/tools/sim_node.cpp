#include "sim_fleet/tools/sim_node.hpp"

#include <algorithm>
#include <chrono>
#include <iostream>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "base/fleet_clock.hpp"

namespace lf::sim {
namespace {

using Clock = std::chrono::steady_clock;

constexpr auto kRetransmitInterval = std::chrono::milliseconds(20);
constexpr auto kRealtimeLoop = std::chrono::milliseconds(1);
constexpr fleet::TimeNs kSeriesPeriod = 20'000'000;  // tracking error over time at 50 Hz

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

Clock::duration wall(double seconds) {
  return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
}

std::vector<std::string> robot_ids(const FleetConfig& config) {
  std::vector<std::string> ids;
  for (const RobotSpec& robot : config.robots) ids.push_back(robot.id);
  return ids;
}

std::string joined(const std::vector<std::string>& items) {
  std::string text;
  for (const std::string& item : items) text.append(text.empty() ? "" : ", ").append(item);
  return text;
}

}  // namespace

SimNode::SimNode(const SimNodeOptions& options)
    : options_(options),
      simulator_(make_fleet_config(options, options.lockstep ? 0 : base::fleet_clock_now())),
      outages_(options.outages, simulator_),
      pose_loss_(options.pose_loss, options.seed, robot_ids(simulator_.config())),
      tracking_(simulator_.config(), options.settle_s, kSeriesPeriod),
      agents_(simulator_.config()),
      next_observation_(simulator_.now()),
      perception_(options.perception),
      next_report_(simulator_.now()),
      end_(options.duration_s ? simulator_.now() + fleet::nanoseconds(*options.duration_s)
                              : std::numeric_limits<fleet::TimeNs>::max()),
      participant_(options.domain),
      poses_(participant_),
      commands_(participant_),
      plans_(participant_),
      states_(participant_) {
  if (options_.report) {
    reporter_ = std::make_unique<ObstacleReporter>(*options_.report,
                                                   [this](const std::string& line) { log(line); });
  }
}

// One write per line: the reporter's thread logs too.
void SimNode::log(const std::string& line) const {
  if (!options_.quiet) std::cerr << std::string("lf-sim: ").append(line).append("\n");
}

void SimNode::run(base::StopSignals& stop) {
  std::ostringstream start;
  start << simulator_.config().robots.size() << " robots of " << options_.instance_file
        << " on domain " << options_.domain.domain_id << " ("
        << dds::describe_network(options_.domain) << "), "
        << (options_.lockstep ? "lock-step" : "real time") << ", poses at "
        << options_.motion_capture.rate_hz << " Hz";
  if (options_.pose_loss > 0) start << ", " << options_.pose_loss * 100 << " % of them lost";
  if (!options_.pedestrians.empty()) start << ", " << options_.pedestrians.size() << " pedestrians";
  if (options_.report) {
    start << " reported to " << options_.report->name() << " at " << options_.report->rate_hz
          << " Hz";
  }
  log(start.str());
  if (options_.report && options_.lockstep) {
    log("--report-obstacles in lock-step: the reports carry simulated positions at simulated "
        "time, and lf-server runs in real time (meant for real-time runs)");
  }
  const Clock::time_point began = Clock::now();
  if (options_.lockstep) {
    run_lockstep(stop);
  } else {
    run_realtime(stop);
  }
  stats_.wall_s = seconds_since(began);
  stats_.poses_dropped = pose_loss_.dropped();
  stats_.stopped_by_signal = stop.requested();
  if (reporter_) {
    reporter_->stop();
    stats_.obstacle_reports = reporter_->counts();
  }
}

bool SimNode::finished() const {
  if (simulator_.now() >= end_) return true;
  if (!options_.end_after_plans_s) return false;
  const std::optional<fleet::TimeNs> plans_end = tracking_.plans_end();
  return plans_end &&
         simulator_.now() >= *plans_end + fleet::nanoseconds(*options_.end_after_plans_s);
}

void SimNode::run_realtime(base::StopSignals& stop) {
  while (!finished() && !stop.wait_for(kRealtimeLoop)) {
    outages_.apply(simulator_);
    simulator_.advance_to(std::min(base::fleet_clock_now(), end_));  // not past --duration-s
    const std::vector<fleet::Pose> poses = pose_loss_.filter(simulator_.poses_due());
    if (!poses.empty()) {
      publish(poses);
      ++stats_.ticks;
      stats_.poses += poses.size();
    }
    observe_if_due();
    report_if_due();
    take_inputs();
  }
}

void SimNode::run_lockstep(base::StopSignals& stop) {
  const Clock::time_point began = Clock::now();
  if (!await_plans(stop)) return;
  bool startup = true;
  while (!finished() && !stop.requested()) {
    // After next_batch: a delivery whose poses are all lost still makes a tick (an empty one,
    // answered at once), so the tracking samples keep the motion-capture cadence.
    const std::vector<fleet::Pose> batch = pose_loss_.filter(next_batch());
    observe_if_due();
    report_if_due();
    publish(batch);
    ++stats_.ticks;
    stats_.poses += batch.size();
    barrier_.expect(batch);
    if (!await_commands(batch, stop, startup)) return;
    if (startup) {
      stats_.startup_wall_s = seconds_since(began);
      log(std::string("first tick answered after ")
              .append(std::to_string(stats_.startup_wall_s))
              .append(" s; running"));
    }
    startup = false;
  }
}

// --wait-for-plans: before the first poses, so that every agent has its plan before it steps
// (which keeps a run deterministic); the agents report their states while they have no poses.
bool SimNode::await_plans(base::StopSignals& stop) {
  const Clock::time_point deadline = Clock::now() + wall(options_.startup_timeout_s);
  for (;;) {
    take_inputs();
    if (plans_followed()) return true;
    if (stop.requested()) return false;
    if (Clock::now() >= deadline) startup_failed();
    states_.wait_for_data(kRetransmitInterval);
  }
}

// Physics steps until motion capture delivers, or one motion-capture period when it has nobody
// to deliver (every robot lost).
std::vector<fleet::Pose> SimNode::next_batch() {
  const fleet::TimeNs physics_step = simulator_.config().physics_step;
  const fleet::TimeNs limit =
      simulator_.now() + fleet::nanoseconds(1.0 / options_.motion_capture.rate_hz);
  for (;;) {
    outages_.apply(simulator_);
    simulator_.advance(physics_step);
    std::vector<fleet::Pose> poses = simulator_.poses_due();
    if (!poses.empty() || simulator_.now() >= limit || finished()) return poses;
  }
}

bool SimNode::await_commands(const std::vector<fleet::Pose>& batch, base::StopSignals& stop,
                             bool startup) {
  const Clock::time_point deadline =
      Clock::now() + wall(startup ? options_.startup_timeout_s : options_.step_timeout_s);
  Clock::time_point last_sent = Clock::now();
  for (;;) {
    take_inputs();
    const bool ready = barrier_.complete() && (!startup || plans_followed());
    if (ready) return true;
    if (stop.requested()) return false;
    const Clock::time_point now = Clock::now();
    if (now >= deadline) {
      if (startup) startup_failed();
      const std::vector<std::string> late = barrier_.owing();
      stats_.timed_out_robots.insert(late.begin(), late.end());
      stats_.command_timeouts += barrier_.give_up();
      log(std::string("no command within the step timeout from ").append(joined(late)));
      return true;
    }
    if (now - last_sent >= kRetransmitInterval) {
      // At the start the whole batch: agents answer a repeated pose with their robot's state too,
      // which is how a plan accepted before this reader matched gets heard.
      const std::vector<fleet::Pose> again = startup ? batch : owed_poses(batch);
      publish(again);
      stats_.retransmissions += again.size();
      last_sent = now;
    }
    const auto wait = std::min(deadline, last_sent + kRetransmitInterval) - Clock::now();
    commands_.wait_for_data(std::max(Clock::duration::zero(), wait));
  }
}

std::vector<fleet::Pose> SimNode::owed_poses(const std::vector<fleet::Pose>& batch) const {
  const std::vector<std::string> owing = barrier_.owing();
  std::vector<fleet::Pose> owed;
  for (const fleet::Pose& pose : batch) {
    if (std::find(owing.begin(), owing.end(), pose.robot) != owing.end()) owed.push_back(pose);
  }
  return owed;
}

void SimNode::startup_failed() const {
  if (!barrier_.complete()) {
    throw std::runtime_error(
        std::string("lock-step start: no command within --startup-timeout-s for ")
            .append(joined(barrier_.owing()))
            .append(" (is lf-agent running with --lockstep on domain ")
            .append(std::to_string(options_.domain.domain_id))
            .append("?)"));
  }
  std::vector<std::string> unplanned, unfollowed;
  for (const RobotTracking& robot : tracking_.robots()) {
    if (!robot.path) {
      unplanned.push_back(robot.id);
    } else if (!agents_.follows(robot.id, robot.plan_id)) {
      unfollowed.push_back(robot.id);
    }
  }
  const std::string domain = std::to_string(options_.domain.domain_id);
  if (!unplanned.empty()) {
    throw std::runtime_error(
        std::string("lock-step start (--wait-for-plans): no plan within --startup-timeout-s for ")
            .append(joined(unplanned))
            .append(" (is lf-play-plan running on domain ")
            .append(domain)
            .append("?)"));
  }
  throw std::runtime_error(
      std::string("lock-step start (--wait-for-plans): no agent reported following its plan "
                  "within --startup-timeout-s for ")
          .append(joined(unfollowed))
          .append(" (is lf-agent running with --lockstep on domain ")
          .append(domain)
          .append("?)"));
}

bool SimNode::plans_followed() const {
  if (!options_.wait_for_plans) return true;
  if (!tracking_.every_robot_has_plan()) return false;
  return std::all_of(tracking_.robots().begin(), tracking_.robots().end(),
                     [&](const RobotTracking& r) { return agents_.follows(r.id, r.plan_id); });
}

void SimNode::take_inputs() {
  for (const fleet::Command& command : commands_.take()) apply(command);
  for (const fleet::PlanMessage& plan : plans_.take()) tracking_.on_plan(plan);
  agents_.on_states(states_.take());
  for (const std::string& rejection : commands_.take_rejections()) {
    log(std::string("command dropped: ").append(rejection));
  }
  for (const std::string& rejection : plans_.take_rejections()) {
    log(std::string("plan dropped: ").append(rejection));
  }
  for (const std::string& rejection : states_.take_rejections()) {
    log(std::string("robot state dropped: ").append(rejection));
  }
}

void SimNode::apply(const fleet::Command& command) {
  const auto applied = applied_.find(command.robot);
  if (applied != applied_.end() && command.stamp < applied->second) return;  // out of order
  barrier_.offer(command);
  if (!simulator_.set_command(command)) {
    ++stats_.commands_refused;
    return;
  }
  applied_[command.robot] = command.stamp;
  ++stats_.commands_applied;
}

void SimNode::publish(const std::vector<fleet::Pose>& poses) {
  for (const fleet::Pose& pose : poses) poses_.write(pose);
  poses_.flush();  // one motion-capture frame, sent together when lf-sim batches its writes
}

void SimNode::observe_if_due() {
  if (simulator_.now() < next_observation_) return;
  tracking_.observe(simulator_.now(), simulator_.true_states());
  const fleet::TimeNs period = fleet::nanoseconds(1.0 / options_.motion_capture.rate_hz);
  next_observation_ = std::max(next_observation_ + period, simulator_.now() - period / 2);
}

void SimNode::report_if_due() {
  if (!reporter_ || simulator_.now() < next_report_) return;
  reporter_->offer(perception_.report(simulator_.moving_obstacles()));
  const fleet::TimeNs period = fleet::nanoseconds(1.0 / options_.report->rate_hz);
  next_report_ = std::max(next_report_ + period, simulator_.now() - period / 2);
}

nlohmann::json SimNode::summary() const {
  return summary_json(simulator_, tracking_, agents_, stats_, options_);
}

}  // namespace lf::sim
