// The mission's ledger: each mission robot's goal and its lifecycle (docs/server.md "Goals"),
// what the other robots occupy, and the statistics the transitions produce.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "clients/missiond/mission_statistics.hpp"
#include "clients/missiond/mission_types.hpp"

namespace lf::missions {

// Where a mission robot's goal stands.
enum class Assignment {
  needs_goal,  // never given one, or its last one failed or was cancelled
  requested,   // ordered, the server's answer not yet seen
  active,      // the server holds it
  arrived,     // reached; the robot waits for its next goal
};

struct RobotRecord {
  std::string id;
  bool in_mission = false;
  bool seen = false;  // its agent's first state has arrived
  bool lost = false;
  std::optional<Vec3> position;
  Assignment assignment = Assignment::needs_goal;
  std::optional<std::int64_t> goal_id;
  std::optional<Vec3> goal;    // mission robots: the last goal ordered; others: their active goal
  Vec3 origin = Vec3::Zero();  // where a mission robot was when its goal was ordered
  Seconds assigned_s = 0;
  Seconds waited_s = 0;      // idle before that order
  Seconds free_since_s = 0;  // when it last became free (reached, failed, or the start)
  Seconds retry_at_s = 0;    // no new goal before this (after a failure)
  bool resend = false;       // its goal vanished with a server restart: order it again as it was
  bool resending = false;    // the pending order is such a re-send

  // The server holds a goal for it (as far as the book knows): other goals keep clear of that
  // goal; without one, the robot holds its position and goals keep clear of the robot.
  bool holds_goal() const {
    if (!in_mission) return goal.has_value();
    return assignment == Assignment::requested || assignment == Assignment::active;
  }
  bool free() const {
    return assignment == Assignment::needs_goal || assignment == Assignment::arrived;
  }
};

struct GoalBookSettings {
  Seconds retry_pause_s = 1.0;  // after a failed, cancelled or refused goal
  double reach_tolerance =
      0.15;  // after a reconnect: a robot this near its vanished goal reached it
  Seconds statistics_window_s = 60;
};

class GoalBook {
 public:
  GoalBook(const std::vector<std::string>& mission_robots, GoalBookSettings settings);

  // Idle times and goals per minute count from here.
  void start(Seconds now);
  bool started() const { return statistics_.started().has_value(); }

  // get_state, e.g. at start and after every reconnect: positions, and which goals survived. A
  // mission goal the server no longer has was reached if the robot is at it, else it is re-sent.
  void observe_fleet(const std::vector<RobotObservation>& robots, Seconds now);
  void observe_position(const std::string& robot, const Vec3& position, bool lost);
  void observe_transition(const GoalTransition& transition, Seconds now);

  void mark_requested(const GoalOrder& order, Seconds now);
  void accepted(const GoalAccepted& accepted, Seconds now);
  void refused(const std::string& robot, Seconds now);
  // No goal for this robot before `until` (e.g. none could be sampled).
  void postpone(const std::string& robot, Seconds until);

  const RobotRecord* find(const std::string& robot) const;
  const std::vector<std::string>& mission_robots() const { return mission_; }
  // The points other robots occupy, for a goal of `robot`: `chosen` goals (orders about to be
  // sent) for their robots, else each robot's goal or, without one, its position; robots for
  // which `skip` is true are left out (they are about to get goals of their own).
  std::vector<Vec3> occupied(const std::string& robot, const std::vector<GoalOrder>& chosen,
                             const std::function<bool(const std::string&)>& skip = {}) const;
  // The same with the robot that occupies each point, for spacing goals by the robots' bodies.
  std::vector<Occupant> occupants(const std::string& robot, const std::vector<GoalOrder>& chosen,
                                  const std::function<bool(const std::string&)>& skip = {}) const;
  // Mission robots whose goal is requested or active.
  int in_flight() const;
  // Mission robots whose agent has not reported yet.
  std::vector<std::string> missing() const;

  MissionStatistics& statistics() { return statistics_; }
  const MissionStatistics& statistics() const { return statistics_; }

 private:
  RobotRecord& record(const std::string& robot);
  void observe_mission_robot(RobotRecord& record, const RobotObservation& robot, Seconds now);
  void reach(RobotRecord& record, std::int64_t goal_id, Seconds now);
  void release(RobotRecord& record, Seconds now, Seconds pause);

  std::vector<std::string> mission_;
  GoalBookSettings settings_;
  std::map<std::string, RobotRecord> robots_;
  MissionStatistics statistics_;
};

}  // namespace lf::missions
