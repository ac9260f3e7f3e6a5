// Where robots without a task wait. A robot that reached its goal, or never had one, is planned to
// hold where it is; drifted by tracking error, or met by a new goal of another robot, that point
// can lie closer than 2r to another goal, and the planner would refuse every later replan for it
// (LF's goals must be 2r apart). Hold points therefore give way: each one that is invalid or too
// close to another goal moves to the nearest clear point around it, while goals of robots with a
// task never move.
#pragma once

#include <vector>

#include "planner/agent_classes.hpp"
#include "planner/instance.hpp"
#include "planner/start_repair.hpp"

namespace lf::planner {

// Moves the goal of each holding agent (AgentTask::hold) that is not valid for its field, or whose
// body at it overlaps the body of an agent with a task or of a holding agent placed before it at
// that one's goal, to the nearest point of horizontal rings around it (steps of d_i/2, out to
// 10 d_i; points nearer the agent's start first on a ring) that is valid, in sight of it (when it
// is valid itself), and clear of all those goals. A hold point with no such point is kept (the
// planner then names it). Returns the moves.
std::vector<Displacement> place_hold_points(Instance& instance, const AgentClasses& classes);

}  // namespace lf::planner
