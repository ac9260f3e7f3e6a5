#include "planner/step_dynamics.hpp"

#include <algorithm>

namespace lf::planner {

StepDynamics StepDynamics::of(const Instance& instance) {
  StepDynamics dynamics;
  dynamics.step_length = instance.travel_distance;
  if (instance.max_acceleration > 0 && instance.step_duration > 0)
    dynamics.max_change =
        instance.max_acceleration * instance.step_duration * instance.step_duration;
  return dynamics;
}

double max_acceleration_of(const Instance& instance, RobotKind kind) {
  const auto& own = kind == RobotKind::ground ? instance.ground_max_acceleration
                                              : instance.multirotor_max_acceleration;
  if (own) return *own;
  if (kind == instance.default_kind() || instance.max_acceleration <= 0)
    return instance.max_acceleration;
  return default_max_acceleration(kind == RobotKind::ground);
}

StepDynamics StepDynamics::of(const Instance& instance, std::size_t agent) {
  StepDynamics dynamics;
  dynamics.step_length = instance.step_of(agent);
  const auto limited = [&](RobotKind kind) {
    return max_acceleration_of(instance, kind) > 0 && instance.step_duration > 0;
  };
  bool fleet_limited = false;
  for (std::size_t i = 0; i < instance.agents.size(); ++i)
    fleet_limited = fleet_limited || limited(instance.kind_of(i));
  const RobotKind kind = instance.kind_of(agent);
  if (limited(kind))
    dynamics.max_change =
        max_acceleration_of(instance, kind) * instance.step_duration * instance.step_duration;
  else if (fleet_limited)
    dynamics.max_change = 2 * dynamics.step_length;
  return dynamics;
}

Vec3 StepDynamics::steer(const Vec3& previous, const Vec3& here, const Vec3& toward) const {
  const Vec3 coast = 2 * here - previous;
  if (!limited()) return toward;
  const Vec3 change = toward - coast;
  const double length = change.norm();
  if (length <= max_change) return toward;
  return coast + change * (max_change / length);
}

bool StepDynamics::feasible(const Vec3& previous, const Vec3& here, const Vec3& next) const {
  constexpr double kSlack = 1e-9;
  if ((next - here).norm() > step_length * (1 + kSlack) + kSlack) return false;
  return !limited() || (next - 2 * here + previous).norm() <= max_change * (1 + kSlack) + kSlack;
}

double StepDynamics::stopping_distance(double length) const {
  if (!limited()) return 0;
  double total = 0;
  for (double step = length - max_change; step > 0; step -= max_change) total += step;
  return total;
}

// After a step s, braking covers s - A, s - 2A, ... while positive: with n = floor(s / A) further
// steps, the whole is (n + 1) s - A n (n + 1) / 2, increasing in s. Solved piece by piece in n.
double StepDynamics::arrival_step(double distance) const {
  if (distance <= 0) return 0;
  if (!limited()) return std::min(distance, step_length);
  if (step_length + stopping_distance(step_length) <= distance) return step_length;
  // When the piece for n fails, the distance is at least A n (n + 1) / 2, so the next piece's
  // solution is at least n A: the first that fits its piece is the one.
  for (int n = 0;; ++n) {
    const double s = (distance + max_change * n * (n + 1) / 2) / (n + 1);
    if (s < (n + 1) * max_change) return std::min(s, step_length);
  }
}

Vec3 StepDynamics::previous_of(const Vec3& start, const Vec3& velocity,
                               double step_duration) const {
  Vec3 step = velocity * step_duration;
  const double length = step.norm();
  if (length > step_length && length > 0) step *= step_length / length;
  return start - step;
}

}  // namespace lf::planner
