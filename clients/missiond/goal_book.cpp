#include "clients/missiond/goal_book.hpp"

#include <algorithm>

#include "fleet_api/goal_state.hpp"

namespace lf::missions {

namespace {

// Positions travel through the server's JSON and come back as they were sent.
bool same_point(const Vec3& a, const Vec3& b) {
  return (a - b).norm() < 1e-6;
}

// Pending by the contracts' goal lifecycle; a name it does not know is not.
bool is_pending(const std::string& state) {
  const std::optional<fleet::GoalState> parsed = fleet::parse_goal_state(state);
  return parsed && fleet::is_pending(*parsed);
}

}  // namespace

GoalBook::GoalBook(const std::vector<std::string>& mission_robots, GoalBookSettings settings)
    : mission_(mission_robots), settings_(settings), statistics_(settings.statistics_window_s) {
  for (const std::string& id : mission_) {
    RobotRecord& robot = record(id);
    robot.in_mission = true;
  }
}

void GoalBook::start(Seconds now) {
  statistics_.start(now);
  for (const std::string& id : mission_) record(id).free_since_s = now;
}

RobotRecord& GoalBook::record(const std::string& robot) {
  RobotRecord& entry = robots_[robot];
  entry.id = robot;
  return entry;
}

const RobotRecord* GoalBook::find(const std::string& robot) const {
  const auto found = robots_.find(robot);
  return found == robots_.end() ? nullptr : &found->second;
}

void GoalBook::observe_fleet(const std::vector<RobotObservation>& robots, Seconds now) {
  for (const RobotObservation& robot : robots) {
    RobotRecord& entry = record(robot.id);
    entry.seen = robot.seen;
    entry.lost = robot.lost;
    if (robot.seen) entry.position = robot.position;
    if (entry.in_mission) {
      observe_mission_robot(entry, robot, now);
    } else if (robot.goal_id) {
      entry.goal_id = robot.goal_id;
      entry.goal = robot.goal;
    } else {
      entry.goal_id.reset();
      entry.goal.reset();
    }
  }
}

void GoalBook::observe_mission_robot(RobotRecord& entry, const RobotObservation& robot,
                                     Seconds now) {
  if (entry.assignment == Assignment::requested) {
    // The order's answer was lost with the connection: the server either made the goal or not.
    if (robot.goal_id && entry.goal && same_point(robot.goal, *entry.goal)) {
      accepted({entry.id, *robot.goal_id}, now);
    } else {
      entry.assignment = Assignment::needs_goal;
      entry.resend = true;
    }
    return;
  }
  if (entry.assignment != Assignment::active || robot.goal_id == entry.goal_id) return;
  if (robot.goal_id) {  // someone else gave the robot a goal meanwhile
    ++statistics_.counts().cancelled;
    release(entry, now, settings_.retry_pause_s);
  } else if (robot.seen && entry.goal &&
             (robot.position - *entry.goal).norm() <= settings_.reach_tolerance) {
    reach(entry, entry.goal_id.value_or(0), now);
  } else {
    entry.assignment = Assignment::needs_goal;
    entry.resend = true;
  }
}

void GoalBook::observe_position(const std::string& robot, const Vec3& position, bool lost) {
  RobotRecord& entry = record(robot);
  entry.seen = true;
  entry.lost = lost;
  entry.position = position;
}

void GoalBook::observe_transition(const GoalTransition& transition, Seconds now) {
  RobotRecord& entry = record(transition.robot);
  if (!entry.in_mission) {
    if (is_pending(transition.to)) {
      entry.goal_id = transition.goal_id;
      entry.goal = transition.position;
    } else if (entry.goal_id == transition.goal_id) {
      entry.goal_id.reset();
      entry.goal.reset();
    }
    return;
  }
  // The creation event may overtake set_goals' reply: it is recognised by its position.
  const bool ours = entry.goal_id == transition.goal_id ||
                    (entry.assignment == Assignment::requested && !entry.goal_id && entry.goal &&
                     same_point(transition.position, *entry.goal));
  if (!ours || entry.free()) return;
  const std::optional<fleet::GoalState> to = fleet::parse_goal_state(transition.to);
  if (!to) return;
  if (fleet::is_pending(*to)) {
    entry.goal_id = transition.goal_id;
    entry.assignment = Assignment::active;
  } else if (*to == fleet::GoalState::reached) {
    reach(entry, transition.goal_id, now);
  } else {  // failed or cancelled
    ++(*to == fleet::GoalState::failed ? statistics_.counts().failed
                                       : statistics_.counts().cancelled);
    release(entry, now, settings_.retry_pause_s);
  }
}

void GoalBook::reach(RobotRecord& entry, std::int64_t goal_id, Seconds now) {
  ReachedGoal goal;
  goal.robot = entry.id;
  goal.goal_id = goal_id;
  goal.assigned_s = entry.assigned_s;
  goal.reached_s = now;
  goal.distance_m = entry.goal ? (*entry.goal - entry.origin).norm() : 0;
  goal.waited_s = entry.waited_s;
  statistics_.note_reached(std::move(goal));
  entry.assignment = Assignment::arrived;
  entry.goal_id = goal_id;
  entry.free_since_s = now;
}

void GoalBook::release(RobotRecord& entry, Seconds now, Seconds pause) {
  entry.assignment = Assignment::needs_goal;
  entry.goal_id.reset();
  entry.resend = false;
  entry.free_since_s = now;
  entry.retry_at_s = now + pause;
}

void GoalBook::mark_requested(const GoalOrder& order, Seconds now) {
  RobotRecord& entry = record(order.robot);
  entry.resending = entry.resend;
  if (!entry.resend) {
    if (entry.assignment == Assignment::active || entry.assignment == Assignment::requested)
      ++statistics_.counts().superseded;
    entry.origin = entry.position.value_or(entry.goal.value_or(order.position));
    entry.waited_s = entry.free() ? std::max(0.0, now - entry.free_since_s) : 0;
    entry.assigned_s = now;
  }
  entry.resend = false;
  entry.assignment = Assignment::requested;
  entry.goal = order.position;
  entry.goal_id.reset();
}

void GoalBook::accepted(const GoalAccepted& answer, Seconds /*now*/) {
  RobotRecord& entry = record(answer.robot);
  ++(entry.resending ? statistics_.counts().resent : statistics_.counts().sent);
  entry.resending = false;
  if (entry.assignment == Assignment::requested) {
    entry.goal_id = answer.goal_id;
    entry.assignment = Assignment::active;
  }
}

void GoalBook::refused(const std::string& robot, Seconds now) {
  RobotRecord& entry = record(robot);
  if (entry.assignment != Assignment::requested) return;
  ++statistics_.counts().refused;
  entry.resending = false;
  release(entry, now, settings_.retry_pause_s);
}

void GoalBook::postpone(const std::string& robot, Seconds until) {
  RobotRecord& entry = record(robot);
  entry.retry_at_s = std::max(entry.retry_at_s, until);
}

std::vector<Vec3> GoalBook::occupied(const std::string& robot, const std::vector<GoalOrder>& chosen,
                                     const std::function<bool(const std::string&)>& skip) const {
  std::vector<Vec3> points;
  for (const Occupant& occupant : occupants(robot, chosen, skip))
    points.push_back(occupant.position);
  return points;
}

std::vector<Occupant> GoalBook::occupants(
    const std::string& robot, const std::vector<GoalOrder>& chosen,
    const std::function<bool(const std::string&)>& skip) const {
  std::vector<Occupant> points;
  for (const GoalOrder& order : chosen)
    if (order.robot != robot) points.push_back({order.robot, order.position});
  for (const auto& [id, entry] : robots_) {
    if (id == robot || (skip && skip(id))) continue;
    if (std::any_of(chosen.begin(), chosen.end(),
                    [&](const GoalOrder& order) { return order.robot == id; }))
      continue;
    if (entry.holds_goal() && entry.goal) {
      points.push_back({id, *entry.goal});
    } else if (entry.seen && entry.position) {
      points.push_back({id, *entry.position});
    }
  }
  return points;
}

int GoalBook::in_flight() const {
  int count = 0;
  for (const std::string& id : mission_) count += find(id)->holds_goal();
  return count;
}

std::vector<std::string> GoalBook::missing() const {
  std::vector<std::string> ids;
  for (const std::string& id : mission_)
    if (!find(id)->seen) ids.push_back(id);
  return ids;
}

}  // namespace lf::missions
