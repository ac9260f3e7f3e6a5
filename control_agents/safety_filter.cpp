#include "control_agents/safety_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "control_agents/braking_barriers.hpp"
#include "control_agents/pair_braking_barrier.hpp"

namespace lf::control {
namespace {

constexpr int kOctagonFaces = 8;

double octagon_inradius(double corner_radius) {
  return corner_radius * std::cos(std::numbers::pi / kOctagonFaces);
}

bool positive(double value) {
  return std::isfinite(value) && value > 0;
}
bool non_negative(double value) {
  return std::isfinite(value) && value >= 0;
}

}  // namespace

SafetyOptions multirotor_safety_options() {
  return {};
}

SafetyOptions ground_safety_options() {
  SafetyOptions options;
  options.braking = 1.8;
  options.horizontal_limit = 2.0;
  return options;
}

const char* to_string(SafetyMode mode) {
  switch (mode) {
    case SafetyMode::unchanged:
      return "unchanged";
    case SafetyMode::adjusted:
      return "adjusted";
    case SafetyMode::own_motion:
      return "own_motion";
    case SafetyMode::braking:
      return "braking";
    case SafetyMode::off:
      return "off";
  }
  return "unknown";
}

std::string SafetyFilter::problem(const SafetyOptions& o, bool planar) {
  if (!positive(o.braking)) return "safety.braking must be positive";
  if (!positive(o.horizontal_limit) || o.braking > octagon_inradius(o.horizontal_limit))
    return "safety.braking must fit inside the horizontal limit (at most cos(pi/8) of it)";
  if (!planar && (!positive(o.up_limit) || !positive(o.down_limit) || o.braking > o.up_limit ||
                  o.braking > o.down_limit))
    return "safety.up_limit and safety.down_limit must be at least safety.braking";
  if (!positive(o.gain)) return "safety.gain must be positive";
  if (!positive(o.braking_gain)) return "safety.braking_gain must be positive";
  if (!non_negative(o.robot_tolerance) || o.robot_tolerance > 0.05 ||
      !non_negative(o.surface_tolerance) || o.surface_tolerance > 0.05)
    return "safety.robot_tolerance and safety.surface_tolerance must be in [0, 0.05] m";
  if (!non_negative(o.robot_margin) || !non_negative(o.surface_margin) ||
      !non_negative(o.person_margin))
    return "safety margins must be >= 0";
  if (!non_negative(o.person_acceleration)) return "safety.person_acceleration must be >= 0";
  if (!non_negative(o.stopped_speed)) return "safety.stopped_speed must be >= 0";
  if (!non_negative(o.response_lag) || o.response_lag > 1)
    return "safety.response_lag must be in [0, 1] s";
  if (!positive(o.range)) return "safety.range must be positive";
  if (!non_negative(o.max_speed)) return "safety.max_speed must be >= 0";
  if (!positive(o.speed_gain)) return "safety.speed_gain must be positive";
  return {};
}

SafetyFilter::SafetyFilter(const SafetyOptions& options, bool planar)
    : options_(options), planar_(planar) {
  add_limits();
}

void SafetyFilter::add_limits() {
  std::size_t count = 0;
  const double face = octagon_inradius(options_.horizontal_limit);
  for (int k = 0; k < kOctagonFaces; ++k) {
    const double angle = 2 * std::numbers::pi * k / kOctagonFaces;
    constraints_[count++] = {Eigen::Vector3d(std::cos(angle), std::sin(angle), 0), face};
  }
  if (planar_) {
    constraints_[count++] = {Eigen::Vector3d::UnitZ(), 0};
    constraints_[count++] = {-Eigen::Vector3d::UnitZ(), 0};
  } else {
    constraints_[count++] = {Eigen::Vector3d::UnitZ(), options_.up_limit};
    constraints_[count++] = {-Eigen::Vector3d::UnitZ(), options_.down_limit};
  }
  limit_count_ = count;
}

void SafetyFilter::add_barriers(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                std::span<const SafetyObject> objects) {
  barrier_count_ = 0;
  const SafetyOptions& o = options_;
  const std::size_t used = std::min(objects.size(), kMaxSafetyObjects);
  Eigen::Vector3d moving = velocity;
  if (planar_) moving.z() = 0;
  add_speed_limit(moving);
  for (std::size_t i = 0; i < used; ++i) {
    const SafetyObject& object = objects[i];
    if ((object.point - position).squaredNorm() > o.range * o.range) continue;
    BarrierGeometry g{position,        velocity,         object.point,
                      object.velocity, object.clearance, object.slides};
    // Every barrier allows for the response lag: a robot closing in goes on doing so for that
    // long before its braking takes effect, towards a robot or a wall as towards a person.
    g.response_lag = o.response_lag;
    // The plane's barriers, and those across an upright axis: heights do not count. Braking
    // across the axis at the full rate stays possible, as the vertical limits are apart.
    if (planar_ || object.upright_axis) {
      g.point.z() = position.z();
      g.point_velocity.z() = 0;
      g.velocity.z() = 0;
    }
    switch (object.kind) {
      case SafetyObjectKind::robot:
        add_robot(g, object);
        break;
      case SafetyObjectKind::surface:
        add_surface(g, object);
        break;
      case SafetyObjectKind::person:
        g.clearance += o.person_margin;
        g.speed_uncertainty = object.speed_uncertainty;
        barriers_[barrier_count_++] = {
            passive_braking_barrier(g,
                                    {o.braking, o.person_acceleration, o.stopped_speed,
                                     o.response_lag, o.person_turns_at_once},
                                    o.gain),
            BarrierRole::always};
        barriers_[barrier_count_++] = {
            relative_braking_barrier(g, o.braking, 1, o.person_acceleration, o.gain),
            BarrierRole::person_clear};
        break;
    }
  }
}

void SafetyFilter::add_speed_limit(const Eigen::Vector3d& velocity) {
  const double speed = velocity.norm();
  if (options_.max_speed <= 0 || speed <= 0) return;
  // The speed the robot reaches through its response lag at its acceleration now counts, as the
  // braking barriers count it. Braking always keeps it: above the limit by more than
  // braking / gain, it asks for no more.
  Eigen::Vector3d acceleration = acceleration_now_;
  if (planar_) acceleration.z() = 0;
  const double after_lag = speed + options_.response_lag * acceleration.dot(velocity) / speed;
  const double most =
      std::max(options_.speed_gain * (options_.max_speed - after_lag), -0.5 * options_.braking);
  barriers_[barrier_count_++] = {{velocity / speed, most}, BarrierRole::always};
}

void SafetyFilter::add_robot(const BarrierGeometry& g, const SafetyObject& object) {
  // Both robots braking to rest must keep them apart, as the planner's plans do
  // (pair_braking_barrier.hpp). Each takes its share against braking, so braking always keeps
  // it; in the robot's own-motion stage it need do no better than brake.
  const SafetyOptions& o = options_;
  const double other = object.braking > 0 ? object.braking : o.braking;
  const BrakingBody self = own_body(g, planar_ || object.upright_axis);
  // The other's acceleration is not known: it may coast on for the whole lag.
  const BrakingBody seen{g.point, g.point_velocity, other, o.response_lag};
  PairBarrierOptions pair{g.clearance + o.robot_margin - o.robot_tolerance,
                          o.braking / (o.braking + other), o.braking_gain, false};
  // Both stages' half-spaces come from one closest approach of the two braking motions.
  const PairBraking braking = pair_braking(self, seen, pair.clearance);
  barriers_[barrier_count_++] = {pair_braking_barrier(braking, self, seen, pair),
                                 BarrierRole::robot_share};
  pair.at_most_braking = true;
  barriers_[barrier_count_++] = {pair_braking_barrier(braking, self, seen, pair),
                                 BarrierRole::always};
}

void SafetyFilter::add_surface(const BarrierGeometry& g, const SafetyObject& object) {
  // The robot braking to rest must stay clear of it, as the planner's plans do, with all of the
  // allowance its own: a centre or an axis kept at a radius, or the plane of a surface.
  const SafetyOptions& o = options_;
  const BrakingBody self = own_body(g, planar_ || object.upright_axis);
  const PairBarrierOptions surface{g.clearance + o.surface_margin - o.surface_tolerance, 1,
                                   o.braking_gain, false};
  const BrakingBody fixed{g.point, Eigen::Vector3d::Zero(), o.braking, 0};
  HalfSpace barrier;
  if (object.box) {
    Eigen::AlignedBox3d box = *object.box;
    if (planar_) box.min().z() = box.max().z() = g.position.z();  // heights do not count
    barrier = box_braking_barrier(self, box, surface);
  } else {
    barrier = object.slides ? surface_braking_barrier(self, g.point, surface)
                            : pair_braking_barrier(self, fixed, surface);
  }
  barriers_[barrier_count_++] = {barrier, BarrierRole::always};
}

BrakingBody SafetyFilter::own_body(const BarrierGeometry& g, bool horizontal) const {
  // The robot goes on at its acceleration now (the filter's commands through the response lag)
  // until a braking command takes effect.
  Eigen::Vector3d acceleration = acceleration_now_;
  if (horizontal) acceleration.z() = 0;
  return {g.position, g.velocity, options_.braking, options_.response_lag, acceleration};
}

bool SafetyFilter::solve(const Eigen::Vector3d& target, bool cooperative, Eigen::Vector3d& out) {
  std::size_t count = limit_count_;
  for (std::size_t i = 0; i < barrier_count_; ++i) {
    const BarrierRole role = barriers_[i].role;
    const bool used =
        role == BarrierRole::always ||
        (cooperative && (role == BarrierRole::robot_share || role == BarrierRole::person_clear));
    if (used) constraints_[count++] = barriers_[i].constraint;
  }
  const Projection projection =
      project_onto_halfspaces(target, std::span<const HalfSpace>(constraints_.data(), count));
  if (projection.feasible) out = projection.point;
  return projection.feasible;
}

SafetyOutcome SafetyFilter::filter(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                   const Eigen::Vector3d& desired,
                                   std::span<const SafetyObject> objects, double dt) {
  if (!options_.enabled) return {desired, SafetyMode::off, 0};
  SafetyOutcome outcome = choose(position, velocity, desired, objects, dt);
  const double follow = options_.response_lag > 0 ? std::min(1.0, dt / options_.response_lag) : 1.0;
  acceleration_now_ += (outcome.acceleration - acceleration_now_) * follow;
  return outcome;
}

SafetyOutcome SafetyFilter::choose(const Eigen::Vector3d& position, const Eigen::Vector3d& velocity,
                                   const Eigen::Vector3d& desired,
                                   std::span<const SafetyObject> objects, double dt) {
  Eigen::Vector3d target = desired;
  if (planar_) target.z() = 0;
  add_barriers(position, velocity, objects);
  SafetyOutcome outcome{Eigen::Vector3d::Zero(), SafetyMode::adjusted, barrier_count_};
  if (solve(target, true, outcome.acceleration)) {
    if ((outcome.acceleration - target).squaredNorm() < 1e-18) outcome.mode = SafetyMode::unchanged;
    return outcome;
  }
  if (solve(target, false, outcome.acceleration)) {
    outcome.mode = SafetyMode::own_motion;
    return outcome;
  }
  return {braking_acceleration(velocity, dt), SafetyMode::braking, barrier_count_};
}

Eigen::Vector3d SafetyFilter::braking_acceleration(const Eigen::Vector3d& velocity,
                                                   double dt) const {
  // Near standstill the braking eases off in proportion to the speed, at a rate slow against the
  // robot's response lag: braking at k v through a lag tau rings, and grows, once k tau passes
  // about 1 (docs/safety.md, "When the constraints contradict").
  const double rate = 1 / std::max({dt, 1e-3, 1.5 * options_.response_lag});
  Eigen::Vector3d brake = Eigen::Vector3d::Zero();
  const Eigen::Vector2d horizontal = velocity.head<2>();
  const double speed = horizontal.norm();
  if (speed > 0) {
    const double magnitude = std::min(octagon_inradius(options_.horizontal_limit), rate * speed);
    brake.head<2>() = -horizontal * (magnitude / speed);
  }
  if (!planar_) {
    const double vertical = velocity.z();
    const double limit = vertical > 0 ? options_.down_limit : options_.up_limit;
    brake.z() = -std::copysign(std::min(limit, rate * std::abs(vertical)), vertical);
  }
  return brake;
}

}  // namespace lf::control
