#include "bench/filtered_executor.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <variant>

namespace lf::bench {

using planner::Vec3;

namespace {

// The filter's clock: every object is fresh (stamped now), so nothing is carried forward.
constexpr fleet::TimeNs kNow = 0;

int substeps_for(double tick, double rate_hz) {
  if (!(tick > 0) || !std::isfinite(tick) || !(rate_hz > 0))
    throw std::invalid_argument("filtered executor: the tick and the sub-step rate must be > 0");
  return std::max(1, static_cast<int>(std::ceil(tick * rate_hz - 1e-9)));
}

// A pedestrian as the server's heartbeat reports it: a moving cylinder (a person) or sphere.
fleet::ObstacleState person_state(const sim::ScriptedObstacle& person, double elapsed) {
  fleet::ObstacleState state;
  state.id = person.spec().id;
  state.stamp = kNow;
  state.velocity = person.velocity_at(elapsed);
  const sim::MovingShape shape = person.shape_at(elapsed);
  if (const auto* cylinder = std::get_if<planner::CylinderObstacle>(&shape)) {
    state.shape = fleet::ObstacleShape::cylinder;
    state.center =
        Vec3(cylinder->center.x(), cylinder->center.y(), 0.5 * (cylinder->z_min + cylinder->z_max));
    state.radius = cylinder->radius;
    state.z_min = cylinder->z_min;
    state.z_max = cylinder->z_max;
  } else {
    const auto& sphere = std::get<planner::SphereObstacle>(shape);
    state.shape = fleet::ObstacleShape::sphere;
    state.center = sphere.center;
    state.radius = sphere.radius;
  }
  return state;
}

}  // namespace

double head_on_speed_limit(const control::SafetyOptions& safety, double radius) {
  // The quadratic 2 v^2 / braking + 2 lag v - gap = 0 in v, for its positive root.
  const double gap = std::max(safety.range - 2 * radius, 0.0);
  const double a = 2 / safety.braking, b = 2 * safety.response_lag;
  return (-b + std::sqrt(b * b + 4 * a * gap)) / (2 * a);
}

control::SafetyOptions safety_options_for(bool planar) {
  return planar ? control::ground_safety_options() : control::multirotor_safety_options();
}

double tracking_speed_limit(const FilteredExecutorOptions& options, bool planar, double radius) {
  return std::min(options.max_speed, head_on_speed_limit(safety_options_for(planar), radius));
}

double FilterActivity::tracking_rms() const {
  return steps > 0 ? std::sqrt(tracking_error_squared_sum / static_cast<double>(steps)) : 0;
}

FilteredExecutor::FilteredExecutor(const planner::Instance& arena, std::vector<std::string> ids,
                                   const std::vector<Vec3>& starts, const TrackingNoise& noise,
                                   std::uint64_t seed, const FilteredExecutorOptions& options)
    : options_(options),
      noise_(noise),
      radius_(arena.agent_radius),
      planar_(arena.workspace.planar()),
      max_speed_(tracking_speed_limit(options, planar_, arena.agent_radius)),
      substeps_(substeps_for(arena.step_duration, options.substep_rate_hz)),
      substep_seconds_(arena.step_duration / substeps_),
      ids_(std::move(ids)),
      safety_options_(safety_options_for(planar_)),
      filters_(starts.size(), control::SafetyFilter(safety_options_, planar_)),
      scene_({.person_acceleration = safety_options_.person_acceleration}),
      statics_(arena, safety_options_.range),
      rng_(seed),
      positions_(starts),
      velocities_(starts.size(), Vec3::Zero()),
      accelerations_(starts.size(), Vec3::Zero()),
      disturbances_(starts.size(), Vec3::Zero()),
      departed_(starts),
      commanded_(starts),
      reference_velocity_(starts.size(), Vec3::Zero()) {
  if (ids_.size() != starts.size())
    throw std::invalid_argument("filtered executor: one id per robot");
  if (!(options_.response_lag > 0) || !(options_.disturbance_correlation > 0) ||
      !(options_.velocity_gain > 0) || !(options_.position_gain >= 0) || !(max_speed_ > 0))
    throw std::invalid_argument(
        "filtered executor: lag, disturbance correlation, velocity gain and speed limit must be "
        "> 0, the position gain >= 0");
  noise_.vertical = noise_.vertical && !planar_;
}

void FilteredExecutor::begin_tick(DispatchedPlan& plan) {
  const double tick = substep_seconds_ * substeps_;
  for (std::size_t robot = 0; robot < positions_.size(); ++robot) {
    departed_[robot] = plan.empty() ? positions_[robot] : plan.current_waypoint(robot);
    commanded_[robot] = plan.empty() ? positions_[robot] : plan.next_waypoint(robot);
    reference_velocity_[robot] = (commanded_[robot] - departed_[robot]) / tick;
  }
  plan.advance();
  substep_ = 0;
}

Vec3 FilteredExecutor::reference_at(std::size_t robot, double fraction) const {
  return departed_[robot] + fraction * (commanded_[robot] - departed_[robot]);
}

void FilteredExecutor::gather_scene_inputs(const std::vector<sim::ScriptedObstacle>& pedestrians,
                                           double elapsed) {
  neighbours_.clear();
  const double braking = safety_options().braking;
  for (std::size_t robot = 0; robot < positions_.size(); ++robot)
    neighbours_.push_back(
        {ids_[robot], kNow, positions_[robot], velocities_[robot], radius_, braking, 0});
  people_.clear();
  for (const sim::ScriptedObstacle& person : pedestrians)
    people_.push_back(person_state(person, elapsed));
}

// The PD command towards the reference now, written as a velocity target so that its speed can
// be limited: kd (v_ref + kp / kd (p_ref - p) - v) is kp (p_ref - p) + kd (v_ref - v).
Vec3 FilteredExecutor::tracking_command(std::size_t robot) const {
  const Vec3 reference = reference_at(robot, static_cast<double>(substep_) / substeps_);
  Vec3 target = reference_velocity_[robot] +
                options_.position_gain / options_.velocity_gain * (reference - positions_[robot]);
  if (target.norm() > max_speed_) target *= max_speed_ / target.norm();
  return options_.velocity_gain * (target - velocities_[robot]);
}

// The tracking command, through the safety filter with the robot's scene.
Vec3 FilteredExecutor::filtered_command(std::size_t robot) {
  const Vec3& p = positions_[robot];
  const Vec3& v = velocities_[robot];
  const Vec3 desired = tracking_command(robot);
  statics_.near(p, radius_, true, static_objects_);
  const auto objects =
      scene_.build(ids_[robot], p, radius_, kNow, neighbours_, people_, static_objects_);
  const control::SafetyOutcome outcome =
      filters_[robot].filter(p, v, desired, objects, substep_seconds_);
  count(outcome.mode);
  return outcome.acceleration;
}

// One step of the Ornstein-Uhlenbeck process per axis, each clipped like the tracking noise.
Vec3 FilteredExecutor::next_disturbance(std::size_t robot) {
  const double sigma = options_.position_gain * noise_.sigma;
  const double keep = std::exp(-substep_seconds_ / options_.disturbance_correlation);
  const double fresh = std::sqrt(1 - keep * keep) * sigma;
  const double clip = noise_.clip_sigmas * sigma;
  Vec3& disturbance = disturbances_[robot];
  // Three draws whether or not z is used, so that planar and 3-D runs share the x, y draws.
  for (int axis = 0; axis < 3; ++axis)
    disturbance[axis] = std::clamp(keep * disturbance[axis] + fresh * gaussian_(rng_), -clip, clip);
  if (!noise_.vertical) disturbance.z() = 0;
  return disturbance;
}

// The realised acceleration approaches the command through the lag, exactly over the sub-step;
// position and velocity take its mean over the sub-step, plus the disturbance.
void FilteredExecutor::integrate(std::size_t robot, const Vec3& command) {
  const double dt = substep_seconds_;
  const double decay = std::exp(-dt / options_.response_lag);
  const Vec3 start = accelerations_[robot];
  const Vec3 mean = command + (start - command) * (options_.response_lag / dt * (1 - decay));
  Vec3 total = mean + next_disturbance(robot);
  if (planar_) total.z() = 0;
  positions_[robot] += velocities_[robot] * dt + 0.5 * total * dt * dt;
  velocities_[robot] += total * dt;
  accelerations_[robot] = command + (start - command) * decay;
}

void FilteredExecutor::count(control::SafetyMode mode) {
  ++activity_.steps;
  activity_.adjusted += mode == control::SafetyMode::adjusted;
  activity_.own_motion += mode == control::SafetyMode::own_motion;
  activity_.braking += mode == control::SafetyMode::braking;
}

ExecutedStep FilteredExecutor::substep(const std::vector<sim::ScriptedObstacle>& pedestrians,
                                       double elapsed) {
  gather_scene_inputs(pedestrians, elapsed);
  std::vector<Vec3> commands;
  commands.reserve(positions_.size());
  // Every robot's filter sees the others where they are at the sub-step's start.
  for (std::size_t robot = 0; robot < positions_.size(); ++robot)
    commands.push_back(filtered_command(robot));
  ExecutedStep step;
  const double from = static_cast<double>(substep_) / substeps_;
  const double to = static_cast<double>(substep_ + 1) / substeps_;
  for (std::size_t robot = 0; robot < positions_.size(); ++robot) {
    integrate(robot, commands[robot]);
    step.departed.push_back(reference_at(robot, from));
    step.commanded.push_back(reference_at(robot, to));
    step.executed.push_back(positions_[robot]);
    step.velocities.push_back(velocities_[robot]);
    activity_.tracking_error_squared_sum +=
        (positions_[robot] - step.commanded.back()).squaredNorm();
    activity_.max_speed = std::max(activity_.max_speed, velocities_[robot].norm());
  }
  ++substep_;
  return step;
}

}  // namespace lf::bench
