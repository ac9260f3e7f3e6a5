// Which plans an agent may follow: its own, non-empty, finite, and newer than the current one.
// Maths: none; the checks a PlanMessage must pass before it becomes the reference.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "fleet_api/robot_messages.hpp"

namespace lf::control {

// Why the plan must be ignored, or empty when it may be followed. current_plan_id is the plan
// being followed, if any; a plan must have a higher id to replace it.
std::string plan_rejection(const fleet::PlanMessage& plan, const std::string& robot,
                           std::optional<std::uint64_t> current_plan_id);

}  // namespace lf::control
