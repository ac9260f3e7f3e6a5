// One write for the batch writer's queue: a record to save, an obstacle removal, or a telemetry
// prune. Implements the variant the queue holds and the writer dispatches on.
#pragma once

#include <variant>

#include "storage/records.hpp"

namespace lf::storage {

// Deletes telemetry older than before_ms (retention).
struct TelemetryPrune {
  TimeMs before_ms = 0;
};

using WriteOp = std::variant<GoalRecord, PlanRecord, EventRecord, ObstacleRecord, ObstacleRemoval,
                             TelemetryRecord, TelemetryPrune>;

}  // namespace lf::storage
