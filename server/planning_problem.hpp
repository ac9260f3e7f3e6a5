// Turns what the server knows into the planner's problem: the configured workspace and static map,
// robots as agents, lost robots and reported obstacles as static or moving obstacles.
#pragma once

#include "planner/instance.hpp"
#include "server/fleet_model.hpp"

namespace lf::server {

// How reported moving obstacles are told to the planner.
struct MovingPrediction {
  // m/s: the radius grows by this along the plan, the uncertainty of a constant-velocity guess.
  double radius_growth = 0.05;
  // m added to the radius from the start: room for the robots' tracking error around people,
  // who do not keep a margin of their own (the fleet's radius has one for robots).
  double margin = 0.05;
  // s: a still copy of each one stays where it is now for this long, in case it stops or turns
  // back (people do; a constant-velocity guess would let robots close in behind them). 0: none.
  double hold_seconds = 1.0;
  // The still copy's radius grows at this fraction of the person's speed (at least at
  // radius_growth): where they may be by then if they turn, which is what leaves a robot resting
  // beside their line no time to react. 0: radius_growth only.
  double hold_spread = 0.0;
  // s: a person whose line meets a side of the workspace within the horizon must turn, and the
  // turn that meets whoever follows them is straight back. A copy walking back from where they are
  // now lasts this long, so robots keep the room to get away when they do (its measurements, and
  // those of the next two: docs/server.md, "Loop"). 0: none.
  double turn_back_seconds = 0.6;
  // The copy walking back grows at this fraction of the person's speed (at least at
  // radius_growth): people turn back at an angle rather than straight back, and the way they
  // take meets a robot beside or behind the way they came. 0: radius_growth only.
  double turn_back_spread = 0.5;
  // s: how far ahead they are predicted (the planner's prediction_horizon, which this replaces).
  // A plan ends only where resting stays clear that long, so a robot leaves its goal as soon as a
  // crossing is predicted. 0: the instance's own.
  double horizon_s = 3.0;
  // Predicted at their recent top speed (ReportedObstacle::recent_top_speed) along the way they
  // head now, not at the speed of the moment: people slow down to turn and speed up again, and a
  // constant-velocity guess at the speed of someone setting off again let robots cross just in
  // front of them.
  bool at_top_speed = true;
  // A person heading for a side of the workspace is predicted to stop there, not to walk on
  // through it: a constant-velocity guess frees the place by the wall a moment after they reach
  // it, and robots closed in behind them as they turned.
  bool stop_at_sides = true;
};

// One guess at where a reported moving obstacle goes, as the planner is told it.
struct PredictedGuess {
  enum class Kind {
    ahead,         // on at its velocity (stopping at a side of the workspace)
    held,          // still where it is now, in case it stops
    turning_back,  // walking back the way it came, in case it turns at a side
  };
  Kind kind = Kind::ahead;
  planner::MovingObstacle obstacle;
};
// Seconds ahead the planner predicts moving obstacles: the prediction's horizon, else the fleet's.
inline double prediction_horizon(const MovingPrediction& prediction,
                                 const planner::Instance& base) {
  return prediction.horizon_s > 0 ? prediction.horizon_s : base.prediction_horizon;
}

// Every guess for a moving obstacle (none for a static one): hedges first, `ahead` last.
// `horizon` is the planner's prediction horizon, in seconds.
std::vector<PredictedGuess> predicted_guesses(const ReportedObstacle& reported,
                                              const MovingPrediction& prediction,
                                              const planner::Workspace& workspace, double horizon);

// The z of the plane ground robot `id` of the fleet file stays in (its start's), or none for a
// multirotor or a robot the file does not name.
std::optional<double> ground_plane(const planner::Instance& base, const std::string& id);

// Agent `id` of the fleet file's `base` with its own body and speed (mixed fleets), at `start`
// towards `goal`; a robot the file does not name keeps the fleet's defaults. A ground robot's
// start and goal are put on its plane: the planner takes it there exactly, while its reported z
// carries a little tracking error.
planner::AgentTask robot_task(const planner::Instance& base, const std::string& id,
                              const Vec3& start, const Vec3& goal, bool hold = false);

// `base` carries the workspace, static obstacles, map and the planner's parameters; its agents
// give each robot's own radius, speed, kind and height (robot_task). Agents follow
// snapshot.robots in order.
planner::Instance planning_problem(const planner::Instance& base, const PlanningSnapshot& snapshot,
                                   const MovingPrediction& prediction);

// Robots planned `margin` (m) larger: room for tracking error around obstacles and each other.
// The workspace grows by as much, so walls bind where they did.
void add_robot_margin(planner::Instance& instance, double margin);
// As add_robot_margin with the margin the instance's goals allow (goals are valid at each robot's
// radius r_i: one closer than r_i + margin to an obstacle, or two whose bodies would not keep
// apart with their radii grown by the margin, shrink it), once the goals are final. Returns the
// margin added.
double add_usable_margin(planner::Instance& instance, double margin);

}  // namespace lf::server
