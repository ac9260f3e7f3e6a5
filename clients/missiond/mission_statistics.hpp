// What a mission achieved: goal counts, goals per minute, per reached goal its time, distance and
// the robot's idle wait before it: sync against async as in the LF paper (Fig. sync_async).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "clients/missiond/mission_types.hpp"

namespace lf::missions {

// One goal that was reached.
struct ReachedGoal {
  std::string robot;
  std::int64_t goal_id = 0;
  Seconds assigned_s = 0;  // when the mission ordered it
  Seconds reached_s = 0;   // when the server said reached
  double distance_m = 0;   // straight line from where the robot was at assignment
  Seconds waited_s = 0;    // the robot's idle time before the assignment
  Seconds duration_s() const { return reached_s - assigned_s; }
};

struct GoalCounts {
  std::int64_t sent = 0;  // goals accepted by the server
  std::int64_t reached = 0;
  std::int64_t failed = 0;       // the server failed them (unreachable, refused by the planner)
  std::int64_t cancelled = 0;    // cancelled by someone else (another client, an operator)
  std::int64_t refused = 0;      // set_goals answered with an error
  std::int64_t superseded = 0;   // replaced by the mission itself before they were reached
  std::int64_t resent = 0;       // sent again after the server lost them (a restart)
  std::int64_t unplaceable = 0;  // no valid goal could be sampled for the robot
};

// Count, median, mean, min and max of some values; the median of an even count is the mean of
// the two middle values. All zero for no values.
struct Distribution {
  std::size_t count = 0;
  double median = 0;
  double mean = 0;
  double min = 0;
  double max = 0;
};
Distribution describe(std::vector<double> values);

class MissionStatistics {
 public:
  explicit MissionStatistics(Seconds window_s = 60) : window_s_(window_s) {}

  // The clock of goals per minute starts here (the first goals).
  void start(Seconds now) { started_s_ = now; }
  std::optional<Seconds> started() const { return started_s_; }
  Seconds elapsed(Seconds now) const { return started_s_ ? now - *started_s_ : 0; }

  GoalCounts& counts() { return counts_; }
  const GoalCounts& counts() const { return counts_; }
  void note_reached(ReachedGoal goal);
  const std::vector<ReachedGoal>& reached() const { return reached_; }

  // Reached goals per minute since start(); 0 before any time has passed.
  double goals_per_minute(Seconds now) const;
  // The same over the last window_s (or since start() when that is shorter).
  double recent_goals_per_minute(Seconds now) const;
  Seconds window() const { return window_s_; }

  Distribution waits() const;
  Distribution distances() const;
  Distribution durations() const;

 private:
  Seconds window_s_;
  std::optional<Seconds> started_s_;
  GoalCounts counts_;
  std::vector<ReachedGoal> reached_;
};

}  // namespace lf::missions
