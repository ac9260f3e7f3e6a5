#include "control_agents/braking_barriers.hpp"

#include <algorithm>
#include <cmath>

namespace lf::control {
namespace {

// Below this centre distance the direction to the other is unknown; the robot's own heading
// stands in for it, so that the barrier at least forbids going on.
constexpr double kMinimumDirectionDistance = 1e-6;  // m
// The direction changes as 1/d; closer than this it is held, so gains stay bounded.
constexpr double kMinimumTurnDistance = 1e-3;  // m

struct Frame {
  Eigen::Vector3d n;         // unit, from the other's point to the robot
  double distance = 0;       // |robot - point|
  double gap = 0;            // distance - clearance
  double root_gap = 0;       // the gap, at least kMinimumBarrierGap: where the root is taken
  Eigen::Vector3d relative;  // velocity of the robot relative to the point
  Eigen::Vector3d turn;      // dn/dt
};

Frame frame_of(const BarrierGeometry& g) {
  Frame f;
  const Eigen::Vector3d offset = g.position - g.point;
  f.distance = offset.norm();
  f.relative = g.velocity - g.point_velocity;
  if (f.distance > kMinimumDirectionDistance) {
    f.n = offset / f.distance;
  } else if (f.relative.norm() > kMinimumDirectionDistance) {
    f.n = -f.relative.normalized();
  } else {
    f.n = Eigen::Vector3d::UnitX();
  }
  f.gap = f.distance - g.clearance;
  f.root_gap = std::max(f.gap, kMinimumBarrierGap);
  const double d = std::max(f.distance, kMinimumTurnDistance);
  f.turn = g.slides ? Eigen::Vector3d::Zero()
                    : Eigen::Vector3d((f.relative - f.n * f.n.dot(f.relative)) / d);
  return f;
}

// The largest speed towards the obstacle from which braking at `braking`, after `lag`, stops the
// robot before an obstacle closing in at `closing` and accelerating by `disturbance` covers
// `gap`: the positive root s of
//   s^2 (braking + disturbance) / (2 braking^2) + s (closing / braking + lag) = gap - closing lag.
struct StoppableSpeed {
  double speed = 0;
  double by_gap = 0;      // d speed / d gap
  double by_closing = 0;  // d speed / d closing (0 while the obstacle does not close in)
};

StoppableSpeed stoppable_speed(double gap, double closing, double braking, double disturbance,
                               double lag) {
  const double kappa = (braking + disturbance) / (2 * braking * braking);
  const double approach = std::max(closing, 0.0);
  const double b = approach / braking + lag;
  const double reach = gap - approach * lag;
  const double root_reach = std::max(reach, kMinimumBarrierGap);
  const double root = std::sqrt(b * b + 4 * kappa * root_reach);
  StoppableSpeed s;
  s.speed = (root - b) / (2 * kappa) + (reach - root_reach) / root;  // the tangent below
  s.by_gap = 1 / root;
  if (closing > 0)
    s.by_closing = ((b / braking - 2 * kappa * lag) / root - 1 / braking) / (2 * kappa);
  return s;
}

}  // namespace

namespace {

// sqrt(2 braking gap), continued by its tangent below kMinimumBarrierGap, and its slope.
struct BrakingRoot {
  double value = 0;
  double slope = 0;
};

BrakingRoot braking_root(const Frame& f, double braking) {
  const double root = std::sqrt(2 * braking * f.root_gap);
  const double slope = braking / root;
  return {root + slope * (f.gap - f.root_gap), slope};
}

double centripetal(const Frame& f, bool slides) {
  if (slides) return 0;
  const double separating = f.n.dot(f.relative);
  return std::max(0.0, f.relative.squaredNorm() - separating * separating) /
         std::max(f.distance, kMinimumTurnDistance);
}

// Inside its envelope (h < 0) a robot is asked to win h back at no more than this share of its
// braking: a demand beyond its limits would leave no command satisfying it, and the filter would
// brake where it is, inside, for good.
constexpr double kRecoveryShare = 0.5;

// How fast a barrier may be used up at value h: gain h^3 (Wang et al.'s class-K function), so
// that far from danger the filter leaves the command alone and near it closes in ever slower;
// below 0, gain h (to push the robot back out at once), bounded by the recovery.
double decay(double gain, double h, double braking) {
  return h > 0 ? gain * h * h * h : std::max(gain * h, -kRecoveryShare * braking);
}

}  // namespace

double relative_barrier_value(const BarrierGeometry& geometry, double braking) {
  Frame f = frame_of(geometry);
  const double separating = f.n.dot(f.relative);
  f.gap -= geometry.response_lag * std::max(0.0, -separating);
  f.root_gap = std::max(f.gap, kMinimumBarrierGap);
  return braking_root(f, braking).value + separating;
}

HalfSpace relative_braking_barrier(const BarrierGeometry& geometry, double braking, double share,
                                   double disturbance, double gain) {
  Frame f = frame_of(geometry);
  const double separating = f.n.dot(f.relative);
  // While closing in, the response lag uses up closing * lag of the gap before braking begins.
  const double closing = std::max(0.0, -separating);
  f.gap -= geometry.response_lag * closing;
  f.root_gap = std::max(f.gap, kMinimumBarrierGap);
  const BrakingRoot root = braking_root(f, braking);
  const double h = root.value + separating;
  // dh/dt = slope (separating + lag d separating/dt) + d separating/dt, with d separating/dt =
  // n.(a - a_other) + centripetal, >= -decay(h); the robot takes its share of it, the other
  // accelerating at the worst towards it.
  const double lag_factor = closing > 0 ? 1 + root.slope * geometry.response_lag : 1;
  const double needed = share * ((-decay(gain, h, braking) - root.slope * separating) / lag_factor -
                                 centripetal(f, geometry.slides)) +
                        disturbance;
  return {-f.n, -needed};
}

HalfSpace passive_braking_barrier(const BarrierGeometry& geometry, const PassiveSafety& passive,
                                  double gain) {
  const Frame f = frame_of(geometry);
  const double disturbance = passive.disturbance;
  // The obstacle's speed at the robot, at the worst its uncertainty allows, and the robot's at it.
  const double walking =
      passive.turns_at_once ? geometry.point_velocity.norm() : f.n.dot(geometry.point_velocity);
  const double closing = walking + geometry.speed_uncertainty;
  const double towards = -f.n.dot(geometry.velocity);
  StoppableSpeed s = stoppable_speed(f.gap, closing, passive.braking, disturbance, passive.lag);
  // A robot at rest is never at fault: passive safety asks it to stop, not to flee, which would
  // push it into whatever is behind it. Keeping clear of people is the keep-clear barrier's job.
  if (s.speed < 0) s = StoppableSpeed{};
  const double h = s.speed + passive.stopped_speed - towards;
  // dh/dt = by_gap n.(v - w) + by_closing d(closing)/dt + n.a + dn/dt.v, where the obstacle's
  // d(closing)/dt = n.a_other + dn/dt.w is at most disturbance + dn/dt.w (by_closing <= 0).
  const double gap_rate = f.n.dot(f.relative);
  // Taken at its whole speed, the closing speed does not change as the line of centres turns.
  const double closing_rate =
      disturbance + (passive.turns_at_once ? 0.0 : f.turn.dot(geometry.point_velocity));
  const double needed = -decay(gain, h, passive.braking) - s.by_gap * gap_rate -
                        s.by_closing * closing_rate - f.turn.dot(geometry.velocity);
  return {-f.n, -needed};
}

}  // namespace lf::control
