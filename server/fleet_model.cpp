#include "server/fleet_model.hpp"

#include <algorithm>
#include <limits>
#include <utility>

#include "fleet_api/state_plausibility.hpp"

namespace lf::server {

FleetModel::FleetModel(std::vector<RobotRecord> robots, FleetModelOptions options)
    : options_(options), robots_(std::move(robots)) {}

RobotRecord* FleetModel::find_robot(const std::string& id) {
  const auto found = std::find_if(robots_.begin(), robots_.end(),
                                  [&](const RobotRecord& robot) { return robot.id == id; });
  return found == robots_.end() ? nullptr : &*found;
}

bool FleetModel::knows(const std::string& robot) const {
  std::lock_guard lock(mutex_);
  return std::any_of(robots_.begin(), robots_.end(),
                     [&](const RobotRecord& record) { return record.id == robot; });
}

std::vector<std::string> FleetModel::robot_ids() const {
  std::lock_guard lock(mutex_);
  std::vector<std::string> ids;
  for (const auto& robot : robots_) ids.push_back(robot.id);
  return ids;
}

FleetModel::Arrival FleetModel::on_robot_state(const fleet::RobotState& state, TimeMs now) {
  std::lock_guard lock(mutex_);
  RobotRecord* robot = find_robot(state.robot);
  if (robot == nullptr) return Arrival::unknown_robot;
  if (implausible_because(state)) return Arrival::implausible;
  const Arrival arrival = !robot->state.has_value() ? Arrival::first_seen
                          : robot->lost             ? Arrival::found_again
                                                    : Arrival::heard;
  robot->state = state;
  robot->last_heard_ms = now;
  robot->lost = false;
  if (arrival != Arrival::heard) ++version_;
  return arrival;
}

std::optional<std::string> FleetModel::implausible_because(const fleet::RobotState& state) const {
  // The workspace never changes: no lock.
  if (!options_.workspace) return fleet::implausible(state);
  return fleet::implausible(state, options_.workspace->min, options_.workspace->max);
}

std::vector<std::string> FleetModel::mark_lost(TimeMs now) {
  std::lock_guard lock(mutex_);
  std::vector<std::string> lost;
  for (auto& robot : robots_) {
    if (!robot.state || robot.lost || now - robot.last_heard_ms <= options_.lost_after_ms) continue;
    robot.lost = true;
    lost.push_back(robot.id);
    ++version_;
  }
  return lost;
}

void FleetModel::transition(Goal& goal, GoalState to, TimeMs now, const std::string& reason) {
  const GoalState from = goal.state;
  goal.state = to;
  // Callers' clocks are read at slightly different moments (the loop's snapshot may predate a
  // goal set meanwhile): a goal never changes before it was made.
  goal.updated_ms = std::max(now, goal.created_ms);
  goal.reason = reason;
  transitions_.push_back({goal, from});
  ++version_;
}

void FleetModel::activate(Goal goal, TimeMs now) {
  if (auto previous = active_.find(goal.robot); previous != active_.end()) {
    transition(previous->second, GoalState::cancelled, now,
               "superseded by goal " + std::to_string(goal.id));
  }
  transition(goal, GoalState::active, now);
  within_since_.erase(goal.robot);
  active_[goal.robot] = std::move(goal);
}

std::vector<Goal> FleetModel::set_goals(const std::vector<GoalRequest>& requests, TimeMs now) {
  std::lock_guard lock(mutex_);
  std::vector<Goal> created;
  for (const auto& request : requests) {
    Goal goal;
    goal.id = next_goal_id_++;
    goal.robot = request.robot;
    goal.position = request.position;
    goal.created_ms = goal.updated_ms = now;
    transitions_.push_back({goal, GoalState::queued, true});
    if (options_.goal_mode == GoalMode::synchronous) {
      if (auto replaced = queued_.find(goal.robot); replaced != queued_.end())
        transition(replaced->second, GoalState::cancelled, now,
                   "superseded by goal " + std::to_string(goal.id));
      queued_[goal.robot] = goal;
    } else {
      activate(goal, now);
    }
    created.push_back(goal);
  }
  if (options_.goal_mode == GoalMode::synchronous) release_queued_if_all_reached(now);
  ++version_;
  return created;
}

std::vector<Goal> FleetModel::cancel_goals_of(const std::vector<std::string>& robots, TimeMs now,
                                              const std::string& reason) {
  std::lock_guard lock(mutex_);
  std::vector<Goal> cancelled;
  for (const auto& robot : robots) {
    for (auto* goals : {&active_, &queued_}) {
      auto found = goals->find(robot);
      if (found == goals->end()) continue;
      transition(found->second, GoalState::cancelled, now, reason);
      cancelled.push_back(found->second);
      goals->erase(found);
    }
  }
  return cancelled;
}

std::vector<Goal> FleetModel::cancel_goal_ids(const std::vector<std::int64_t>& ids, TimeMs now,
                                              const std::string& reason) {
  std::lock_guard lock(mutex_);
  std::vector<Goal> cancelled;
  for (auto* goals : {&active_, &queued_}) {
    for (auto it = goals->begin(); it != goals->end();) {
      if (std::find(ids.begin(), ids.end(), it->second.id) == ids.end()) {
        ++it;
        continue;
      }
      transition(it->second, GoalState::cancelled, now, reason);
      cancelled.push_back(it->second);
      it = goals->erase(it);
    }
  }
  return cancelled;
}

std::optional<Goal> FleetModel::fail_goal(const std::string& robot, TimeMs now,
                                          const std::string& reason) {
  std::lock_guard lock(mutex_);
  auto found = active_.find(robot);
  if (found == active_.end()) return std::nullopt;
  transition(found->second, GoalState::failed, now, reason);
  Goal failed = found->second;
  active_.erase(found);
  return failed;
}

void FleetModel::update_goals(TimeMs now) {
  std::lock_guard lock(mutex_);
  for (auto it = active_.begin(); it != active_.end();) {
    const RobotRecord* robot = find_robot(it->first);
    const bool inside =
        robot && robot->state && !robot->lost &&
        (robot->state->position - it->second.position).norm() <= options_.target_radius;
    if (!inside) {
      within_since_.erase(it->first);
      ++it;
      continue;
    }
    const TimeMs since = within_since_.try_emplace(it->first, now).first->second;
    if (now - since < options_.settle_ms) {
      ++it;
      continue;
    }
    transition(it->second, GoalState::reached, now);
    within_since_.erase(it->first);
    it = active_.erase(it);
  }
  if (options_.goal_mode == GoalMode::synchronous) release_queued_if_all_reached(now);
}

void FleetModel::release_queued_if_all_reached(TimeMs now) {
  if (!active_.empty() || queued_.empty()) return;
  auto batch = std::move(queued_);
  queued_.clear();
  for (auto& [robot, goal] : batch) activate(std::move(goal), now);
}

std::vector<GoalTransition> FleetModel::take_transitions() {
  std::lock_guard lock(mutex_);
  return std::exchange(transitions_, {});
}

void FleetModel::upsert_obstacles(const std::vector<ReportedObstacle>& obstacles, TimeMs now) {
  std::lock_guard lock(mutex_);
  for (ReportedObstacle obstacle : obstacles) {
    obstacle.updated_ms = now;
    obstacle.recent_top_speed = obstacle.velocity.norm();
    obstacle.top_speed_ms = now;
    const auto known = obstacles_.find(obstacle.id);
    if (known != obstacles_.end() && now - known->second.top_speed_ms <= kTopSpeedWindowMs &&
        known->second.recent_top_speed > obstacle.recent_top_speed) {
      obstacle.recent_top_speed = known->second.recent_top_speed;
      obstacle.top_speed_ms = known->second.top_speed_ms;
    }
    obstacles_[obstacle.id] = std::move(obstacle);
  }
  ++version_;
  note_obstacles_changed();
}

std::vector<std::string> FleetModel::remove_obstacles(const std::vector<std::string>& ids) {
  std::lock_guard lock(mutex_);
  std::vector<std::string> unknown;
  for (const auto& id : ids) {
    if (obstacles_.erase(id) == 0) unknown.push_back(id);
  }
  ++version_;
  if (unknown.size() < ids.size()) note_obstacles_changed();
  return unknown;
}

std::vector<std::string> FleetModel::expire_obstacles(TimeMs now) {
  std::lock_guard lock(mutex_);
  std::vector<std::string> expired;
  for (auto it = obstacles_.begin(); it != obstacles_.end();) {
    if (it->second.expires_ms && *it->second.expires_ms <= now) {
      expired.push_back(it->first);
      it = obstacles_.erase(it);
    } else {
      ++it;
    }
  }
  if (!expired.empty()) {
    ++version_;
    note_obstacles_changed();
  }
  return expired;
}

void FleetModel::set_goal_mode(GoalMode mode) {
  std::lock_guard lock(mutex_);
  options_.goal_mode = mode;
  ++version_;
}

GoalMode FleetModel::goal_mode() const {
  std::lock_guard lock(mutex_);
  return options_.goal_mode;
}

void FleetModel::restore(const std::vector<Goal>& goals,
                         const std::vector<ReportedObstacle>& obstacles, std::int64_t next_id) {
  std::lock_guard lock(mutex_);
  for (const Goal& goal : goals) {
    if (find_robot(goal.robot) == nullptr) continue;
    (goal.state == GoalState::queued ? queued_ : active_)[goal.robot] = goal;
  }
  for (const auto& obstacle : obstacles) obstacles_[obstacle.id] = obstacle;
  next_goal_id_ = std::max(next_goal_id_, next_id);
  ++version_;
  if (!obstacles.empty()) note_obstacles_changed();
}

void FleetModel::note_plan_dispatched(const std::vector<std::string>& robots, TimeMs now) {
  std::lock_guard lock(mutex_);
  for (const auto& id : robots) {
    if (RobotRecord* robot = find_robot(id)) robot->plan_dispatched_ms = now;
  }
}

namespace {

// States and reports are up to a period old when the loop plans (agents report at 10 Hz, a robot
// flies 1 m/s): each is carried forward at its own velocity to the snapshot's time, so that the
// plan starts where the robot and the pedestrian are, not where they were. Ages outside
// [0, kMaxExtrapolationMs] (clock trouble, a stale report) are not extrapolated.
constexpr TimeMs kMaxExtrapolationMs = 500;

Vec3 carried_forward(const Vec3& position, const Vec3& velocity, TimeMs age_ms) {
  if (age_ms <= 0 || age_ms > kMaxExtrapolationMs || !velocity.allFinite()) return position;
  return position + velocity * (static_cast<double>(age_ms) / 1000.0);
}

void carry_forward(ReportedObstacle& obstacle, TimeMs age_ms) {
  if (!obstacle.moving()) return;
  Vec3 shift = carried_forward(Vec3::Zero(), obstacle.velocity, age_ms);
  if (auto* sphere = std::get_if<planner::SphereObstacle>(&obstacle.shape)) {
    sphere->center += shift;
  } else if (auto* cylinder = std::get_if<planner::CylinderObstacle>(&obstacle.shape)) {
    cylinder->center += shift.head<2>();
  }
}

}  // namespace

PlanningSnapshot FleetModel::snapshot(TimeMs now) const {
  std::lock_guard lock(mutex_);
  PlanningSnapshot snapshot;
  snapshot.taken_ms = now;
  for (const auto& robot : robots_) {
    if (!robot.state) continue;
    if (robot.lost || robot.state->status == fleet::AgentStatus::failsafe) {
      snapshot.unplanned_robots.push_back(robot.state->position);
      continue;
    }
    const TimeMs age = now - static_cast<TimeMs>(robot.state->stamp / 1'000'000);
    const Vec3 position = carried_forward(robot.state->position, robot.state->velocity, age);
    PlanningSnapshot::Robot planned{robot.id, position, position, {}, robot.state->velocity};
    if (!planned.velocity.allFinite()) planned.velocity.setZero();
    if (auto goal = active_.find(robot.id); goal != active_.end()) {
      planned.goal = goal->second.position;
      planned.goal_id = goal->second.id;
    }
    snapshot.robots.push_back(std::move(planned));
  }
  for (const auto& [id, obstacle] : obstacles_) {
    if (obstacle.expires_ms && *obstacle.expires_ms <= now) continue;
    snapshot.obstacles.push_back(obstacle);
    carry_forward(snapshot.obstacles.back(), now - obstacle.updated_ms);
  }
  return snapshot;
}

std::vector<RobotRecord> FleetModel::robots() const {
  std::lock_guard lock(mutex_);
  return robots_;
}

std::vector<Goal> FleetModel::goals() const {
  std::lock_guard lock(mutex_);
  std::vector<Goal> goals;
  for (const auto& [robot, goal] : active_) goals.push_back(goal);
  for (const auto& [robot, goal] : queued_) goals.push_back(goal);
  return goals;
}

std::vector<Goal> FleetModel::goals_alongside(const std::vector<std::string>& robots) const {
  std::lock_guard lock(mutex_);
  const auto& pursued = options_.goal_mode == GoalMode::synchronous ? queued_ : active_;
  std::vector<Goal> goals;
  for (const auto& [robot, goal] : pursued)
    if (std::find(robots.begin(), robots.end(), robot) == robots.end()) goals.push_back(goal);
  return goals;
}

std::vector<ReportedObstacle> FleetModel::obstacles() const {
  std::lock_guard lock(mutex_);
  std::vector<ReportedObstacle> obstacles;
  for (const auto& [id, obstacle] : obstacles_) obstacles.push_back(obstacle);
  return obstacles;
}

std::uint64_t FleetModel::version() const {
  std::lock_guard lock(mutex_);
  return version_;
}

std::uint64_t FleetModel::obstacles_version() const {
  std::lock_guard lock(mutex_);
  return obstacles_version_;
}

std::uint64_t FleetModel::wait_for_obstacle_change(std::uint64_t seen,
                                                   std::chrono::steady_clock::time_point deadline,
                                                   std::stop_token stop) const {
  std::unique_lock lock(mutex_);
  obstacles_changed_.wait_until(lock, stop, deadline, [&] { return obstacles_version_ != seen; });
  return obstacles_version_;
}

void FleetModel::note_obstacles_changed() {
  ++obstacles_version_;
  obstacles_changed_.notify_all();
}

}  // namespace lf::server
