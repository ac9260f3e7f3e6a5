#include "control_agents/pair_braking_barrier.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "world/plan_reference.hpp"

namespace lf::control {
namespace {

// Below this speed a robot is at rest: it has no direction to brake along.
constexpr double kRestSpeed = 1e-9;  // m/s
// Closer than this the direction between the two braking motions is unknown.
constexpr double kMinimumDirectionDistance = 1e-9;  // m

// The braking motions are compared from this time on: what a robot does now changes where it is
// only later, and from then on its velocity always counts, so a robot inside the clearance is
// pushed out.
constexpr double kLookaheadStart = 0.01;  // s

// One robot's motion if it brakes now, in continuous time: on at its acceleration now for its
// lag, then braking along its velocity at its rate to rest (the planner's BrakingMotion is the
// same on waypoints, without the lag). `s` is the time from now.
class LaggedBraking {
 public:
  explicit LaggedBraking(const BrakingBody& body)
      : body_(body),
        lag_(body.lag),
        after_lag_(body.velocity + body.acceleration * body.lag),
        speed_(after_lag_.norm()) {
    if (speed_ > kRestSpeed) heading_ = after_lag_ / speed_;
    stop_time_ = speed_ > kRestSpeed ? speed_ / body.braking : 0;
  }

  double lag() const { return lag_; }
  double end() const { return lag_ + stop_time_; }

  Eigen::Vector3d position(double s) const {
    const Eigen::Vector3d& p = body_.position;
    const Eigen::Vector3d& v = body_.velocity;
    const Eigen::Vector3d& a = body_.acceleration;
    if (s <= lag_) return p + v * s + 0.5 * a * s * s;
    const double braked = std::min(s - lag_, stop_time_);
    return p + v * lag_ + 0.5 * a * lag_ * lag_ + after_lag_ * braked -
           0.5 * body_.braking * braked * braked * heading_;
  }
  Eigen::Vector3d velocity(double s) const {
    if (s <= lag_) return body_.velocity + body_.acceleration * s;
    if (s >= end()) return Eigen::Vector3d::Zero();
    return after_lag_ - body_.braking * (s - lag_) * heading_;
  }
  // The acceleration over a stretch that begins at s.
  Eigen::Vector3d acceleration(double s) const {
    if (s < lag_) return body_.acceleration;
    if (s >= end()) return Eigen::Vector3d::Zero();
    return -body_.braking * heading_;
  }
  // Braking as a command now: along the velocity the robot will have when braking bites.
  Eigen::Vector3d braking_now() const { return -body_.braking * heading_; }

  // d position(s) / d velocity, applied to a direction (the Jacobian is symmetric).
  Eigen::Vector3d position_by_velocity(double s, const Eigen::Vector3d& direction) const {
    if (s <= lag_) return s * direction;
    const Eigen::Vector3d along = heading_ * heading_.dot(direction);
    if (s >= end()) return lag_ * direction + speed_ / (2 * body_.braking) * (direction + along);
    const double braked = s - lag_;
    const double bend = body_.braking * braked * braked / (2 * speed_);
    return s * direction - bend * (direction - along);
  }
  // d position(s) / d acceleration, divided by the lag: what a command buys per second, as the
  // acceleration moves towards it at (command - acceleration) / lag. Without a lag the command
  // is the acceleration, and it buys what a velocity change does.
  Eigen::Vector3d position_by_command(double s, const Eigen::Vector3d& direction) const {
    if (lag_ <= 0) return position_by_velocity(s, direction);
    if (s <= lag_) return s * s / (2 * lag_) * direction;
    return position_by_velocity(s, direction) - 0.5 * lag_ * direction;
  }
  // The drift of a margin with `direction` as its gradient in position: the part of its rate that
  // comes of the robot's velocity and of its acceleration now, with a command of 0. Without a lag
  // the acceleration is the command and adds nothing.
  double drift(double s, const Eigen::Vector3d& direction) const {
    const double moving = direction.dot(body_.velocity);
    if (lag_ <= 0) return moving;
    const Eigen::Vector3d& a = body_.acceleration;
    return moving + (position_by_velocity(s, direction) - position_by_command(s, direction)).dot(a);
  }

 private:
  BrakingBody body_;
  double lag_;
  Eigen::Vector3d after_lag_;  // the velocity when braking bites
  double speed_;
  double stop_time_ = 0;
  Eigen::Vector3d heading_ = Eigen::Vector3d::Zero();
};

// The time at which the two braking motions come closest (the latest of equal ones), from
// `start` on.
double closest_time(const LaggedBraking& mine, const LaggedBraking& theirs, double start) {
  std::array<double, 5> times{start, mine.lag(), theirs.lag(), mine.end(), theirs.end()};
  for (double& time : times) time = std::max(time, start);
  std::sort(times.begin(), times.end());
  double best_time = start;
  double best = (mine.position(start) - theirs.position(start)).squaredNorm();
  for (int i = 0; i + 1 < static_cast<int>(times.size()); ++i) {
    const double from = times[i], length = times[i + 1] - from;
    if (length <= 0) continue;
    const Eigen::Vector3d alpha = mine.position(from) - theirs.position(from);
    const Eigen::Vector3d beta = (mine.velocity(from) - theirs.velocity(from)) * length;
    const Eigen::Vector3d gamma =
        0.5 * (mine.acceleration(from) - theirs.acceleration(from)) * length * length;
    const world::QuadraticClosest closest = world::closest_on_quadratic(alpha, beta, gamma);
    if (closest.squared_distance <= best) {
      best = closest.squared_distance;
      best_time = from + closest.u * length;
    }
  }
  return best_time;
}

}  // namespace

PairBraking pair_braking(const BrakingBody& robot, const BrakingBody& other, double clearance) {
  const LaggedBraking mine(robot), theirs(other);
  const double s = closest_time(mine, theirs, kLookaheadStart);
  const Eigen::Vector3d offset = mine.position(s) - theirs.position(s);
  const double distance = offset.norm();
  Eigen::Vector3d direction;
  if (distance > kMinimumDirectionDistance) {
    direction = offset / distance;
  } else if ((robot.position - other.position).norm() > kMinimumDirectionDistance) {
    direction = (robot.position - other.position).normalized();
  } else {
    direction = Eigen::Vector3d::UnitX();
  }
  PairBraking out;
  out.margin = distance - clearance;
  out.by_own_velocity = mine.position_by_velocity(s, direction);
  out.by_other_velocity = -theirs.position_by_velocity(s, direction);
  out.by_own_command = mine.position_by_command(s, direction);
  out.by_other_command = -theirs.position_by_command(s, direction);
  out.drift = mine.drift(s, direction) + theirs.drift(s, -direction);
  return out;
}

PairBraking surface_braking(const BrakingBody& robot, const Eigen::Vector3d& point,
                            double clearance) {
  const LaggedBraking mine(robot);
  const Eigen::Vector3d offset = robot.position - point;
  const double distance = offset.norm();
  Eigen::Vector3d normal = Eigen::Vector3d::UnitX();  // on the point and at rest: any way out
  if (distance > kMinimumDirectionDistance)
    normal = offset / distance;
  else if (robot.velocity.norm() > kRestSpeed)
    normal = -robot.velocity.normalized();
  // Along the normal the motion is a parabola over the lag and monotone while braking: it is
  // nearest at one of its ends or at the parabola's turn (the latest of equal ones).
  std::array<double, 4> times{kLookaheadStart, mine.lag(), mine.end(), kLookaheadStart};
  const double normal_acceleration = normal.dot(robot.acceleration);
  if (normal_acceleration > 0) times[3] = -normal.dot(robot.velocity) / normal_acceleration;
  double s = kLookaheadStart, nearest = normal.dot(mine.position(s) - point);
  for (double time : times) {
    time = std::clamp(time, kLookaheadStart, std::max(mine.end(), kLookaheadStart));
    const double along = normal.dot(mine.position(time) - point);
    if (along < nearest || (along == nearest && time > s)) nearest = along, s = time;
  }
  PairBraking out;
  out.margin = nearest - clearance;
  out.by_own_velocity = mine.position_by_velocity(s, normal);
  out.by_own_command = mine.position_by_command(s, normal);
  out.drift = mine.drift(s, normal);
  return out;
}

namespace {

// Golden-section steps over a stretch of a braking motion: its positions lie on one segment, or
// on a short parabola, in order, so the distance to a convex solid is unimodal in time.
constexpr int kGoldenSteps = 48;

template <class Distance>
double golden_nearest(const Distance& distance, double lo, double hi) {
  const double ratio = (std::sqrt(5.0) - 1) / 2;
  for (int step = 0; step < kGoldenSteps && hi - lo > 1e-6; ++step) {
    const double left = hi - ratio * (hi - lo), right = lo + ratio * (hi - lo);
    if (distance(left) < distance(right))
      hi = right;
    else
      lo = left;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

PairBraking box_braking(const BrakingBody& robot, const Eigen::AlignedBox3d& box,
                        double clearance) {
  const LaggedBraking mine(robot);
  const auto distance = [&](double s) { return box.exteriorDistance(mine.position(s)); };
  const double stop = std::max(mine.end(), kLookaheadStart);
  const double lag_end = std::clamp(mine.lag(), kLookaheadStart, stop);
  // Over the lag and over the braking, each on its own: a short parabola, then a segment.
  double s = golden_nearest(distance, kLookaheadStart, lag_end);
  const double braking = golden_nearest(distance, lag_end, stop);
  if (distance(braking) <= distance(s)) s = braking;
  // Of the ends and the brackets, the nearest; at rest, the latest, so a robot inside is pushed
  // out.
  for (const double end : {kLookaheadStart, lag_end, stop})
    if (distance(end) <= distance(s)) s = end;
  const Eigen::Vector3d at = mine.position(s);
  const Eigen::Vector3d nearest = at.cwiseMax(box.min()).cwiseMin(box.max());
  const Eigen::Vector3d offset = at - nearest;
  Eigen::Vector3d normal;
  if (offset.norm() > kMinimumDirectionDistance) {
    normal = offset.normalized();
  } else {  // inside: out through the nearest face
    const Eigen::Vector3d to_min = at - box.min(), to_max = box.max() - at;
    Eigen::Index axis_min = 0, axis_max = 0;
    const double below = to_min.minCoeff(&axis_min), above = to_max.minCoeff(&axis_max);
    normal = Eigen::Vector3d::Zero();
    if (below < above)
      normal[axis_min] = -1;
    else
      normal[axis_max] = 1;
  }
  PairBraking out;
  out.margin = offset.norm() - clearance;
  out.by_own_velocity = mine.position_by_velocity(s, normal);
  out.by_own_command = mine.position_by_command(s, normal);
  out.drift = mine.drift(s, normal);
  return out;
}

namespace {

// The robot's share of the allowance as a half-space, given the barrier and how the other's
// braking (if any) changes it.
HalfSpace share_of(const PairBraking& pair, const LaggedBraking& mine, double others_braking,
                   const PairBarrierOptions& options, double own_rate) {
  const Eigen::Vector3d& g = pair.by_own_command;
  const double own_braking = g.dot(mine.braking_now());
  const double both_braking = pair.drift + own_braking + others_braking;
  // The least g . a the robot must reach.
  double demand = own_braking - options.share * (options.gain * pair.margin + both_braking);
  if (pair.margin < 0) demand = std::min(demand, std::max(own_braking, 0.5 * own_rate * g.norm()));
  if (options.at_most_braking) demand = std::min(demand, own_braking);
  return {-g, -demand};
}

}  // namespace

HalfSpace surface_braking_barrier(const BrakingBody& robot, const Eigen::Vector3d& point,
                                  const PairBarrierOptions& options) {
  const PairBraking surface = surface_braking(robot, point, options.clearance);
  return share_of(surface, LaggedBraking(robot), 0, options, robot.braking);
}

HalfSpace box_braking_barrier(const BrakingBody& robot, const Eigen::AlignedBox3d& box,
                              const PairBarrierOptions& options) {
  const PairBraking margin = box_braking(robot, box, options.clearance);
  return share_of(margin, LaggedBraking(robot), 0, options, robot.braking);
}

HalfSpace pair_braking_barrier(const BrakingBody& robot, const BrakingBody& other,
                               const PairBarrierOptions& options) {
  return pair_braking_barrier(pair_braking(robot, other, options.clearance), robot, other, options);
}

HalfSpace pair_braking_barrier(const PairBraking& pair, const BrakingBody& robot,
                               const BrakingBody& other, const PairBarrierOptions& options) {
  const LaggedBraking theirs(other);
  return share_of(pair, LaggedBraking(robot), pair.by_other_command.dot(theirs.braking_now()),
                  options, robot.braking);
}

}  // namespace lf::control
