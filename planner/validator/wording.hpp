// How the validator's messages spell numbers, points, agents and their radii, shared by its checks
// so that every violation names things the same way.
#pragma once

#include <sstream>
#include <string>

#include "planner/instance.hpp"

namespace lf::planner::validation {

inline std::string format(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

inline std::string format(const Vec3& p) {
  std::ostringstream out;
  out << '(' << p.x() << ", " << p.y() << ", " << p.z() << ')';
  return out.str();
}

// How messages refer to an agent: its id, or its index when the id is empty.
inline std::string agent_name(const Instance& instance, std::size_t index) {
  const std::string& id = instance.agents[index].id;
  return id.empty() ? "agents[" + std::to_string(index) + "]" : "agent " + id;
}

inline std::string step_name(std::size_t k) {
  return "step " + std::to_string(k) + " -> " + std::to_string(k + 1);
}

// The agent's radius as a message names it: "agent_radius" unless it has its own ("its radius
// 0.3"), so that a uniform fleet's messages read as they always have.
inline std::string radius_label(const Instance& instance, std::size_t agent) {
  const double radius = instance.radius_of(agent);
  return radius == instance.agent_radius ? "agent_radius" : "its radius " + format(radius);
}

// The same, always with the number: "agent_radius 0.2" or "its radius 0.3".
inline std::string radius_words(const Instance& instance, std::size_t agent) {
  const double radius = instance.radius_of(agent);
  return radius == instance.agent_radius ? "agent_radius " + format(radius)
                                         : "its radius " + format(radius);
}

}  // namespace lf::planner::validation
