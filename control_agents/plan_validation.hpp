// Which plans an agent may follow: its own, non-empty, finite, of sane size and speed, on the
// agent's clock, and newer than the current one. Maths: none; the checks a PlanMessage must pass
// before it becomes the reference (a hostile or corrupt sample must not become one).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "fleet_api/robot_messages.hpp"

namespace lf::control {

struct PlanLimits {
  double min_step_s = 1e-3;     // a plan's dt: shorter steps divide into infinite speeds
  double max_step_s = 10.0;     // the planner's steps are well under a second
  double max_lead_s = 10.0;     // how far ahead of the agent's clock a plan may start
  double max_speed_mps = 20.0;  // between waypoints and at the start: beyond any robot
};

// Why the plan must be ignored, or empty when it may be followed. current_plan_id is the plan
// being followed, if any; a plan must have a higher id to replace it. `now` is the agent's
// clock when it has one (a plan may not start more than max_lead_s after it).
std::string plan_rejection(const fleet::PlanMessage& plan, const std::string& robot,
                           std::optional<std::uint64_t> current_plan_id,
                           std::optional<fleet::TimeNs> now = std::nullopt,
                           const PlanLimits& limits = {});

}  // namespace lf::control
