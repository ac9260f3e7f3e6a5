// Robots already inside a moving obstacle's clearance (a pedestrian walked up to them, tracking
// error): a per-robot cut of the predicted radius that recovers over time. LF's feedback loop.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "planner/instance.hpp"

namespace lf::planner {

// One robot's cut of one moving obstacle's radius.
struct ShrunkObstacle {
  std::string id;      // the moving obstacle
  std::string agent;   // the robot inside its clearance
  double deficit = 0;  // metres cut from the radius (at time 0 when backing, else at step 0's end)
  bool may_rest = false;  // cornered: it may hold still in step 0 instead of backing away
};

// Refusing to plan would leave such a robot on a stale plan, and cutting the radius to today's
// clearance every replan would let a pedestrian (or tracking noise) push it in a little each
// time. So the cut makes the distance it has now its clearance at time 0 and recovers at
// recovery_speed (m/s) from then on: the robot must back away at once and win clearance back
// during step 0 itself, the only part of a plan sure to be flown before the next replan. A robot
// that cannot (no step of length d_i or d_i/2 that `static_motion_valid` accepts and that does)
// may hold still through step 0 instead (every robot may, with `backing` false: for when the
// others' robots leave no way out). Other robots see the whole radius. Writes the cuts into
// `instance` (MovingObstacle::deficits, replacing those there) and returns them.
enum class Backing { where_possible, never };
// Backing straight away is the only way to win clearance at once from a person walking at a
// robot, and it leads along their line into the next wall. A robot may instead give up `metres`
// of its distance to step aside (recovering from then on as above), but no dip takes its cut
// beyond `max_cut`: repeated every replan it is a ratchet, and this bounds it.
struct Dip {
  double metres = 0;
  double max_cut = 0;
};
std::vector<ShrunkObstacle> fit_moving_obstacles_to_starts(
    Instance& instance, double recovery_speed,
    const std::function<bool(int agent, const Vec3&, const Vec3&)>& static_motion_valid,
    Backing backing = Backing::where_possible, Dip dip = {});

// Lets each of `agents` (indices into instance.agents) hold still through step 0 against every
// moving obstacle, keeping any larger cut already there. For robots that the search would find
// trapped: each obstacle's own cut assumed a way back, but no step the search may take is clear
// of all of them at once (the way back left the search's steps, or led into another obstacle).
// Without this the search has no configuration beyond the starts, and the whole fleet no plan.
// Returns the cuts made (may_rest true).
std::vector<ShrunkObstacle> let_agents_hold(Instance& instance, double recovery_speed,
                                            const std::vector<int>& agents);

}  // namespace lf::planner
