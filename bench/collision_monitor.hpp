// Ground truth of the closed-loop benchmark: collisions in what the robots actually executed,
// judged on the executed positions (each tick's, or each sub-step's for an executor that has
// them) and, for robot pairs and static obstacles, on the straight moves between them;
// beside them the envelope breaches (robots' spheres touching, collision or not) and the
// robot-pedestrian contacts by fault (ISO 3691-4's passive safety: a robot touching a person must
// be stopped).
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "bench/pedestrian_crowd.hpp"
#include "bench/tracking_executor.hpp"
#include "planner/instance.hpp"
#include "planner/validator/validator.hpp"

namespace lf::bench {

// Contact closer than these counts as a collision; the slack below the plan's own clearances
// (2r and r) absorbs the tracking noise the plans cannot know about.
struct CollisionCriterion {
  double robot_robot_slack = 0.1;  // centres closer than 2r - this
  double obstacle_slack = 0.05;    // centre closer than r - this to a static obstacle's surface
  double pedestrian_slack = 0.05;  // or to a pedestrian's surface
  // A breach of the envelope ends only this far outside it, so a robot grazing it is one breach.
  double release_margin = 0.01;
  // A robot-pedestrian contact is the robot's fault when its velocity towards the person at the
  // contact's first tick is above this (m/s): it was not stopped. Otherwise it is the person's.
  double at_fault_approach_speed = 0.1;
};

struct CollisionEvent {
  int tick = 0;      // the move from tick - 1 to tick (robot pairs), or the position at tick
  std::string kind;  // robot-robot | robot-obstacle | robot-pedestrian
  std::string robot;
  std::string other;    // the other robot or the pedestrian; empty for static obstacles
  double distance = 0;  // centre distance (robot pairs) or centre-to-surface (pedestrians)
  // The same for the commanded, noise-free move (NaN for static obstacles), and whether that
  // move kept the plan's own clearance (2r, r): if so, tracking noise alone made the contact.
  double commanded_distance = 0;
  bool commanded_clear = false;
};

// Collisions count once per tick: moves checked in sub-steps of one tick count as one move.
struct CollisionTally {
  int robot_robot = 0;       // (pair, move) with a closest approach below the criterion
  int robot_obstacle = 0;    // (robot, move) whose swept sphere touches a static obstacle
  int robot_pedestrian = 0;  // (robot, pedestrian, tick)
  double min_robot_distance = std::numeric_limits<double>::infinity();        // centres
  double min_pedestrian_clearance = std::numeric_limits<double>::infinity();  // to surfaces
  double min_obstacle_clearance = std::numeric_limits<double>::infinity();    // centre to surface
  // Envelope breaches, one per entry (left again only release_margin outside): a pair's centres
  // closer than 2r on a move, a robot's swept centre within r of a static obstacle, or within r
  // of a pedestrian's surface at a tick. Each collision lies inside one of these.
  int robot_robot_breaches = 0;
  int robot_obstacle_breaches = 0;
  int robot_pedestrian_breaches = 0;
  // Robot-pedestrian contacts: the robot_pedestrian_breaches again (one per entry), and those the
  // robot is at fault for (moving towards the person faster than at_fault_approach_speed).
  int robot_pedestrian_contacts = 0;
  int robot_pedestrian_at_fault_contacts = 0;
  std::vector<CollisionEvent> first_events;  // the first few of each kind, for reproduction
  int total() const { return robot_robot + robot_obstacle + robot_pedestrian; }
  int breaches() const {
    return robot_robot_breaches + robot_obstacle_breaches + robot_pedestrian_breaches;
  }
};

class CollisionMonitor {
 public:
  // One tick lasts arena.step_duration (one plan step); throws std::invalid_argument unless it is
  // positive and finite.
  CollisionMonitor(const planner::Instance& arena, std::vector<std::string> robot_ids,
                   const CollisionCriterion& criterion = {});

  // The robots moved from `before` as `step` says, arriving at `tick` (or at one of its
  // sub-steps: the moves of one tick may be checked in several calls), where the crowd now is.
  void check_move(int tick, const std::vector<planner::Vec3>& before, const ExecutedStep& step,
                  const PedestrianCrowd& crowd);
  const CollisionTally& tally() const { return tally_; }
  const CollisionCriterion& criterion() const { return criterion_; }

 private:
  void check_robot_pairs(int tick, const std::vector<planner::Vec3>& before,
                         const ExecutedStep& step);
  void check_static(int tick, const std::vector<planner::Vec3>& before, const ExecutedStep& step);
  void check_pedestrians(int tick, const ExecutedStep& step, const PedestrianCrowd& crowd);
  void check_static_envelope(const std::vector<planner::Vec3>& before, const ExecutedStep& step);
  bool track_breach(char& inside, double gap, int& count) const;
  static bool first_this_tick(int& last_tick, int tick);
  void count_contact(const planner::Vec3& velocity, const planner::Vec3& towards_person);
  void report(CollisionEvent event);

  double agent_radius_;
  double tick_seconds_;
  std::vector<std::string> ids_;
  CollisionCriterion criterion_;
  planner::StaticGeometry geometry_;
  std::vector<planner::Obstacle> obstacles_;  // the arena's, for the distances to them
  CollisionTally tally_;
  // Whether each pair (i * n + j), each robot near the static obstacles, and each (robot,
  // pedestrian) is inside the envelope now.
  std::vector<char> pairs_inside_, static_inside_, pedestrians_inside_;
  // The last tick each pair, robot (static obstacles) and (robot, pedestrian) collided in.
  std::vector<int> pairs_collided_, static_collided_, pedestrians_collided_;
};

}  // namespace lf::bench
