#include "storage/record_validation.hpp"

#include <cmath>
#include <limits>

#include "storage/storage_error.hpp"

namespace lf::storage {
namespace {

constexpr std::uint64_t kMaxStoredId =
    static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());

std::string field_of(const std::string& parent, const char* name) {
  return std::string(parent).append(".").append(name);
}

void require_finite(double value, const std::string& field) {
  if (!std::isfinite(value)) throw InvalidRecord(field, "not a finite number");
}

void require_positive(double value, const std::string& field) {
  require_finite(value, field);
  if (value <= 0) throw InvalidRecord(field, "must be positive");
}

void require_non_negative(double value, const std::string& field) {
  require_finite(value, field);
  if (value < 0) throw InvalidRecord(field, "must not be negative");
}

template <int N>
void require_finite(const Eigen::Matrix<double, N, 1>& v, const std::string& field) {
  static constexpr const char* kAxes[] = {"x", "y", "z"};
  for (int i = 0; i < N; ++i) require_finite(v[i], field_of(field, kAxes[i]));
}

void require_time(TimeMs time, const std::string& field) {
  if (time < 0) throw InvalidRecord(field, "must be a unix time in ms (not negative)");
}

void require_id(const std::string& id, const std::string& field) {
  if (id.empty()) throw InvalidRecord(field, "must not be empty");
}

void require_storable(std::uint64_t id, const std::string& field) {
  if (id > kMaxStoredId) throw InvalidRecord(field, "above 2^63 - 1");
}

// NaN and infinities would be written as null by the JSON dump: refuse them instead.
void require_finite(const nlohmann::json& value, const std::string& field) {
  if (value.is_number_float()) require_finite(value.get<double>(), field);
  if (value.is_array()) {
    for (std::size_t i = 0; i < value.size(); ++i) {
      require_finite(value[i],
                     std::string(field).append("[").append(std::to_string(i)).append("]"));
    }
  }
  if (value.is_object()) {
    for (const auto& [key, item] : value.items())
      require_finite(item, field_of(field, key.c_str()));
  }
}

void validate_shape(const SphereShape& sphere, const std::string& field) {
  require_finite(sphere.center, field_of(field, "center"));
  require_positive(sphere.radius, field_of(field, "radius"));
}

void validate_shape(const CylinderShape& cylinder, const std::string& field) {
  require_finite(cylinder.center, field_of(field, "center"));
  require_positive(cylinder.radius, field_of(field, "radius"));
  require_finite(cylinder.z_min, field_of(field, "z_min"));
  require_finite(cylinder.z_max, field_of(field, "z_max"));
  if (cylinder.z_max < cylinder.z_min) throw InvalidRecord(field_of(field, "z_max"), "below z_min");
}

void validate_shape(const BoxShape& box, const std::string& field) {
  require_finite(box.min, field_of(field, "min"));
  require_finite(box.max, field_of(field, "max"));
  if ((box.max.array() < box.min.array()).any()) {
    throw InvalidRecord(field_of(field, "max"), "below min on some axis");
  }
}

}  // namespace

void validate(const GoalRecord& goal) {
  require_id(goal.goal_id, "goal.goal_id");
  require_finite(goal.position, "goal.position");
  require_time(goal.created_ms, "goal.created_ms");
  require_time(goal.updated_ms, "goal.updated_ms");
  if (goal.updated_ms < goal.created_ms) {
    throw InvalidRecord("goal.updated_ms", "before goal.created_ms");
  }
}

void validate(const PlanRecord& plan) {
  require_storable(plan.plan_id, "plan.plan_id");
  require_time(plan.time_ms, "plan.time_ms");
  require_non_negative(plan.solve_time_ms, "plan.solve_time_ms");
  if (plan.cost) require_finite(*plan.cost, "plan.cost");
  if (plan.robots < 0) throw InvalidRecord("plan.robots", "must not be negative");
  if (plan.reused_from_step < -1) throw InvalidRecord("plan.reused_from_step", "below -1");
}

void validate(const EventRecord& event) {
  require_time(event.time_ms, "event.time_ms");
  require_finite(event.detail, "event.detail");
}

void validate(const ObstacleShape& shape, const std::string& field) {
  std::visit([&](const auto& primitive) { validate_shape(primitive, field); }, shape);
}

void validate(const ObstacleRecord& obstacle) {
  require_id(obstacle.obstacle_id, "obstacle.obstacle_id");
  validate(obstacle.shape, "obstacle.shape");
  if (obstacle.velocity) require_finite(*obstacle.velocity, "obstacle.velocity");
  if (obstacle.expires_ms) require_time(*obstacle.expires_ms, "obstacle.expires_ms");
  require_time(obstacle.updated_ms, "obstacle.updated_ms");
}

void validate(const ObstacleRemoval& removal) {
  require_id(removal.obstacle_id, "obstacle.obstacle_id");
  require_time(removal.time_ms, "obstacle.time_ms");
}

void validate(const TelemetryRecord& telemetry) {
  require_id(telemetry.robot, "telemetry.robot");
  require_time(telemetry.time_ms, "telemetry.time_ms");
  require_finite(telemetry.position, "telemetry.position");
  require_finite(telemetry.velocity, "telemetry.velocity");
  require_non_negative(telemetry.tracking_error, "telemetry.tracking_error");
  require_storable(telemetry.plan_id, "telemetry.plan_id");
}

}  // namespace lf::storage
