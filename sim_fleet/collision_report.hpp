// The collision monitor's findings as JSON, for recordings and reports: the thresholds, the
// closest approaches, every collision event and every robot-person contact (times in nanoseconds
// on the fleet clock).
#pragma once

#include <nlohmann/json.hpp>

#include "sim_fleet/collision_monitor.hpp"

namespace lf::sim {

// {"thresholds": {...slacks, release_margin, at_fault_approach_speed}, "summary": {min_* (null
//  when never measured), *_collisions, *_breaches, robot_moving_contacts,
//  robot_moving_at_fault_contacts}, "events": [{"kind", "robot", "other", "onset_ns", "end_ns"
//  (null while it lasts), "distance_at_onset", "min_distance", "threshold"}], "contacts":
//  [{"robot", "other", "onset_ns", "end_ns", "approach_speed" (m/s at the onset), "at_fault"}]}
nlohmann::json collision_report_json(const CollisionMonitor& monitor);

}  // namespace lf::sim
