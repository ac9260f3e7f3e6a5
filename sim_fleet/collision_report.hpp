// The collision monitor's findings as JSON, for recordings and reports: the thresholds, the
// closest approaches and every collision event (times in nanoseconds on the fleet clock).
#pragma once

#include <nlohmann/json.hpp>

#include "sim_fleet/collision_monitor.hpp"

namespace lf::sim {

// {"thresholds": {...slacks, release_margin}, "summary": {min_* (null when never measured),
//  *_collisions, *_breaches}, "events": [{"kind", "robot", "other", "onset_ns", "end_ns" (null
//  while it lasts), "distance_at_onset", "min_distance", "threshold"}]}
nlohmann::json collision_report_json(const CollisionMonitor& monitor);

}  // namespace lf::sim
