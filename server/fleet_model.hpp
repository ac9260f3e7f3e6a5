// What the server knows of its fleet: robots (from their agents' states), goals with their
// lifecycle, and reported obstacles with their lifetimes. Thread-safe; no I/O of its own.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <stop_token>
#include <string>
#include <variant>
#include <vector>

#include "fleet_api/goal_state.hpp"
#include "fleet_api/robot_messages.hpp"
#include "planner/instance.hpp"

namespace lf::server {

using TimeMs = std::int64_t;  // unix milliseconds, as everywhere in the API
using planner::Vec3;

// The goal lifecycle is the contracts' (fleet_api/goal_state.hpp), as the mission history's.
using fleet::GoalState;

struct Goal {
  std::int64_t id = 0;
  std::string robot;
  Vec3 position = Vec3::Zero();
  GoalState state = GoalState::queued;
  TimeMs created_ms = 0;
  TimeMs updated_ms = 0;
  std::string reason;  // why it was cancelled or failed
};

// A goal that changed state, for history and subscribers.
struct GoalTransition {
  Goal goal;  // after the change
  GoalState from = GoalState::queued;
  bool created = false;  // the goal was just made (from means nothing)
};

struct ReportedObstacle {
  std::string id;
  planner::Obstacle shape;           // sphere, cylinder or box
  Vec3 velocity = Vec3::Zero();      // moving when non-zero (spheres and cylinders only)
  std::optional<TimeMs> expires_ms;  // time to live, if given
  TimeMs updated_ms = 0;
  // m/s: the fastest it was reported moving within kTopSpeedWindowMs (FleetModel keeps it), so a
  // person slowed by a turn is still known to walk at their usual pace.
  double recent_top_speed = 0;
  TimeMs top_speed_ms = 0;  // when it was reported that fast
  bool moving() const { return velocity.squaredNorm() > 0; }
};

// How long a moving obstacle's top speed is remembered: longer than people take to turn.
inline constexpr TimeMs kTopSpeedWindowMs = 3000;

struct RobotRecord {
  std::string id;
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  double radius = 0;  // m, its own (a mixed fleet's robots differ); 0: not told
  std::optional<fleet::RobotState> state;  // the newest from its agent, none before it appears
  TimeMs last_heard_ms = 0;
  bool lost = false;
  TimeMs plan_dispatched_ms = 0;
};

enum class GoalMode { asynchronous, synchronous };

// What the planning loop plans from: robots that have appeared, their goals (their position when
// they have none) and the obstacles now.
struct PlanningSnapshot {
  struct Robot {
    std::string id;
    Vec3 position;
    Vec3 goal;
    std::optional<std::int64_t> goal_id;  // the active goal, if any
    Vec3 velocity = Vec3::Zero();         // m/s, as its agent last reported it
  };
  std::vector<Robot> robots;  // in configuration order, live ones only
  // Robots not planned, as static obstacles where they were last heard of: lost ones (silent),
  // and those in failsafe, which follow no plan (blind, or not hearing the server).
  std::vector<Vec3> unplanned_robots;
  std::vector<ReportedObstacle> obstacles;  // live ones
  TimeMs taken_ms = 0;
};

struct FleetModelOptions {
  TimeMs lost_after_ms = 1000;  // a robot whose agent is silent this long is lost
  TimeMs settle_ms = 300;       // a goal is reached after this long within the target radius
  double target_radius = 0.1;
  GoalMode goal_mode = GoalMode::asynchronous;
  // States outside it (give or take a metre) are refused: fleet_api/state_plausibility.hpp.
  // None: positions are bounded by its box of 100 km only (the other limits still hold).
  std::optional<planner::Workspace> workspace{};
};

class FleetModel {
 public:
  FleetModel(std::vector<RobotRecord> robots, FleetModelOptions options);

  bool knows(const std::string& robot) const;
  std::vector<std::string> robot_ids() const;

  // A robot's agent reported: whether the robot was known and heard, appeared for the first
  // time, or is back after it was lost; or the state was refused, the robot not being one of the
  // fleet's or the state no robot's (fleet_api/state_plausibility.hpp).
  enum class Arrival { heard, first_seen, found_again, unknown_robot, implausible };
  Arrival on_robot_state(const fleet::RobotState& state, TimeMs now);
  // Why on_robot_state() refuses `state` as implausible, or nothing.
  std::optional<std::string> implausible_because(const fleet::RobotState& state) const;
  // Robots silent past lost_after_ms, now marked lost (each once).
  std::vector<std::string> mark_lost(TimeMs now);

  struct GoalRequest {
    std::string robot;
    Vec3 position;
  };
  // New goals; robots not named keep theirs. Asynchronous: each becomes active at once and
  // replaces the robot's previous goal (cancelled, "superseded"). Synchronous: queued until every
  // active goal is reached, then all start together. Unknown robots must be rejected before.
  std::vector<Goal> set_goals(const std::vector<GoalRequest>& requests, TimeMs now);
  // Cancels the robots' active and queued goals; returns the cancelled goals.
  std::vector<Goal> cancel_goals_of(const std::vector<std::string>& robots, TimeMs now,
                                    const std::string& reason);
  std::vector<Goal> cancel_goal_ids(const std::vector<std::int64_t>& ids, TimeMs now,
                                    const std::string& reason);
  // The planner found the robot's goal unreachable.
  std::optional<Goal> fail_goal(const std::string& robot, TimeMs now, const std::string& reason);
  // Goals whose robot has stayed within target_radius for settle_ms; synchronous mode then
  // releases the queued batch when none is left active.
  void update_goals(TimeMs now);
  // Transitions since the last call, oldest first.
  std::vector<GoalTransition> take_transitions();

  void upsert_obstacles(const std::vector<ReportedObstacle>& obstacles, TimeMs now);
  // Ids that were not known are returned (the rest are removed).
  std::vector<std::string> remove_obstacles(const std::vector<std::string>& ids);
  // Obstacles past their time to live, removed now.
  std::vector<std::string> expire_obstacles(TimeMs now);

  void set_goal_mode(GoalMode mode);
  GoalMode goal_mode() const;
  // Restores goals and obstacles read back after a restart; goal ids continue after `next_id`.
  void restore(const std::vector<Goal>& goals, const std::vector<ReportedObstacle>& obstacles,
               std::int64_t next_id);
  void note_plan_dispatched(const std::vector<std::string>& robots, TimeMs now);

  PlanningSnapshot snapshot(TimeMs now) const;
  std::vector<RobotRecord> robots() const;
  std::vector<Goal> goals() const;  // active and queued
  // The goals that new goals for `robots` would be pursued alongside: the other robots' active
  // goals (asynchronous), or their queued ones, which start together with these (synchronous).
  std::vector<Goal> goals_alongside(const std::vector<std::string>& robots) const;
  std::vector<ReportedObstacle> obstacles() const;
  // Bumped by every change the planner should react to (goals, obstacles, robots appearing).
  std::uint64_t version() const;
  // Bumped by every change to the reported obstacles: reports, removals, expiries and restores.
  std::uint64_t obstacles_version() const;
  // Blocks until obstacles_version() differs from `seen`, `deadline` passes or `stop` is
  // requested, and returns obstacles_version() then: the heartbeat wakes on changes, not polls.
  std::uint64_t wait_for_obstacle_change(std::uint64_t seen,
                                         std::chrono::steady_clock::time_point deadline,
                                         std::stop_token stop) const;

 private:
  RobotRecord* find_robot(const std::string& id);
  void transition(Goal& goal, GoalState to, TimeMs now, const std::string& reason = {});
  void activate(Goal goal, TimeMs now);
  void release_queued_if_all_reached(TimeMs now);
  void note_obstacles_changed();  // mutex_ held

  mutable std::mutex mutex_;
  FleetModelOptions options_;
  std::vector<RobotRecord> robots_;             // configuration order
  std::map<std::string, Goal> active_;          // by robot
  std::map<std::string, Goal> queued_;          // by robot (synchronous mode)
  std::map<std::string, TimeMs> within_since_;  // by robot: inside the target radius since
  std::map<std::string, ReportedObstacle> obstacles_;
  std::vector<GoalTransition> transitions_;
  std::int64_t next_goal_id_ = 1;
  std::uint64_t version_ = 0;
  std::uint64_t obstacles_version_ = 0;
  mutable std::condition_variable_any obstacles_changed_;  // with mutex_
};

}  // namespace lf::server
