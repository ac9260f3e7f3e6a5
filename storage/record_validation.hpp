// Checks every record before it is queued for writing, so that the writer thread only sees rows it
// can store. Implements validate(): throws InvalidRecord naming the field (e.g. "goal.position.x").
#pragma once

#include "storage/records.hpp"

namespace lf::storage {

void validate(const GoalRecord& goal);
void validate(const PlanRecord& plan);
void validate(const EventRecord& event);
void validate(const ObstacleShape& shape, const std::string& field = "obstacle.shape");
void validate(const ObstacleRecord& obstacle);
void validate(const ObstacleRemoval& removal);
void validate(const TelemetryRecord& telemetry);

}  // namespace lf::storage
