// Goals a moving obstacle will pass over before the prediction ends: for this plan, the nearest
// clear spot in sight of the goal instead. LF's feedback loop (section "Feedback Loop
// Integration").
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include "planner/agent_classes.hpp"
#include "planner/instance.hpp"

namespace lf::planner {

struct RefugeSettings {
  // Goals a moving obstacle will pass over move to a refuge for the plan; off: they stay, and the
  // search may find no plan that ends clear of the obstacles.
  bool move_goals = true;
  // Where a robot waits (its goal, or a refuge) also keeps clear of each moving obstacle that
  // stops at a side (MovingObstacle::stops_after) walking back from there the way it came (its
  // mirror image in the side, at its speed): people turn at walls, and a robot resting in their
  // way back, say in the strip between their line and the wall, was caught there or fled along
  // it ahead of them. Judged only for where robots wait, not for the plan's moves.
  bool walk_back_from_sides = true;
};

struct GoalRefuge {
  std::string agent;
  Vec3 goal;    // the robot's own goal
  Vec3 refuge;  // where this plan takes it instead
};

// A plan may end only where resting stays clear of every moving obstacle until the horizon, so a
// goal that a person will cross in four seconds leaves the search nothing to finish at: it runs
// out of time and the robot waits on the person's line, or flees along it. Each such goal (not
// clear from the earliest step its robot could reach it) is replaced in `instance` by the point
// of rings around it (steps of d_i/2, out to 10 d_i) that is clear from the earliest step its
// robot could reach that point, valid for its field, in sight of the goal and clear of every
// other goal by the bodies; a point the robot reaches by a straight move at full speed clear of the
// moving obstacles comes first (the nearest clear spot is often in a person's wake, across their
// line), then the ring nearest the goal, then the point nearest the robot. With
// settings.walk_back_from_sides, a goal in the way back of someone heading for a side is moved too,
// and points clear of those ways back come before the others. A goal with no such point is kept,
// and so is every goal not yet looked at when `deadline` passes. Returns the replacements; later
// replans restore the goal once it is clear.
std::vector<GoalRefuge> move_goals_out_of_the_way(
    Instance& instance, const AgentClasses& classes, const RefugeSettings& settings = {},
    std::chrono::steady_clock::time_point deadline = std::chrono::steady_clock::time_point::max());

// Each moving obstacle that stops at a side walking back from there: its mirror image in the
// side (from c + 2 t v at -v, passing its stop when it does), which never stops.
std::vector<MovingObstacle> walking_back_from_sides(const std::vector<MovingObstacle>& moving);

// Sets the goal of each agent in `refuges` to its refuge (`&GoalRefuge::refuge`) or back to its
// own goal (`&GoalRefuge::goal`).
void set_goals(Instance& instance, const std::vector<GoalRefuge>& refuges,
               Vec3 GoalRefuge::*target);

}  // namespace lf::planner
