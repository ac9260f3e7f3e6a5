// A mission policy: decides which robots get which goals when, from what the GoalBook knows.
// The policies of the LF paper's experiments derive from it (asynchronous, synchronous, follow).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "clients/missiond/goal_book.hpp"
#include "clients/missiond/goal_sampler.hpp"
#include "clients/missiond/mission_types.hpp"

namespace lf::missions {

class Mission {
 public:
  Mission(const std::vector<std::string>& robots, GoalBookSettings settings, GoalSampler sampler);
  virtual ~Mission() = default;
  Mission(const Mission&) = delete;
  Mission& operator=(const Mission&) = delete;

  virtual const char* name() const = 0;

  // Nothing is ordered before start(); lf-missiond starts once every robot has appeared.
  void start(Seconds now);
  bool started() const { return book_.started(); }

  void observe_fleet(const std::vector<RobotObservation>& robots, Seconds now) {
    book_.observe_fleet(robots, now);
  }
  void observe_position(const std::string& robot, const Vec3& position, bool lost) {
    book_.observe_position(robot, position, lost);
  }
  void observe_transition(const GoalTransition& transition, Seconds now) {
    book_.observe_transition(transition, now);
  }
  // A reported obstacle's centre and velocity (obstacle_changes); for policies that follow one.
  virtual void observe_obstacle(const std::string& /*id*/, const Vec3& /*centre*/,
                                const Vec3& /*velocity*/) {}

  // The goals to send now, in one set_goals: first the goals a server restart lost, then the
  // policy's. They count as requested until accepted() or refused() reports the answer.
  std::vector<GoalOrder> orders(Seconds now);
  void accepted(const std::vector<GoalAccepted>& goals, Seconds now);
  void refused(const std::vector<GoalOrder>& orders, Seconds now);

  const GoalBook& book() const { return book_; }
  const MissionStatistics& statistics() const { return book_.statistics(); }
  const GoalSampler& sampler() const { return sampler_; }

 protected:
  // The policy's goals at `now`, after `chosen` (re-sends); returns `chosen` with its own added.
  virtual std::vector<GoalOrder> choose(Seconds now, std::vector<GoalOrder> chosen) = 0;

  // A sampled goal for `robot` clear of `chosen` and of every other robot except those `skip`
  // names; without one the robot is counted unplaceable and postponed by the retry pause.
  std::optional<GoalOrder> sample_for(const std::string& robot,
                                      const std::vector<GoalOrder>& chosen, Seconds now,
                                      const std::function<bool(const std::string&)>& skip = {});
  // A free, seen mission robot whose retry pause is over.
  bool ready_for_goal(const RobotRecord& robot, Seconds now) const;

  GoalBook book_;
  GoalSampler sampler_;
  GoalBookSettings settings_;
};

}  // namespace lf::missions
