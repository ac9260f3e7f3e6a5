// A robot's body, for keeping robots of a mixed fleet apart: a multirotor is a sphere of its
// radius; a ground robot is a vertical cylinder of its radius standing on the floor, up to its
// height. Two multirotors keep r_i + r_j between centres; two ground robots keep r_i + r_j
// horizontally; a multirotor keeps r_i + r_j horizontally from a ground robot or flies at least
// its own radius above that robot's top. One home for the planner, its validator, the agents'
// safety filters and the simulator's ground truth.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "world/convex_minimum.hpp"
#include "world/plan_reference.hpp"
#include "world/shapes.hpp"

namespace lf::world {

enum class RobotKind : std::uint8_t { multirotor = 0, ground = 1 };

// "multirotor" or "ground": the kind as files and reports spell it.
constexpr const char* to_string(RobotKind kind) {
  return kind == RobotKind::ground ? "ground" : "multirotor";
}
inline std::optional<RobotKind> robot_kind_named(std::string_view name) {
  if (name == "multirotor") return RobotKind::multirotor;
  if (name == "ground") return RobotKind::ground;
  return std::nullopt;
}

struct RobotBody {
  RobotKind kind = RobotKind::multirotor;
  double radius = 0;  // m
  double height = 0;  // m, the z of a ground robot's top; unused for multirotors
  bool operator==(const RobotBody&) const = default;
};

namespace body_detail {

inline Vec3 horizontal(const Vec3& v) {
  return {v.x(), v.y(), 0};
}

// Of a multirotor `flyer` and a ground robot `rover`: the z the flyer's centre must keep above.
inline double overflight_z(const RobotBody& flyer, const RobotBody& rover, double margin) {
  return rover.height + flyer.radius + margin;
}

// Whether some stretch of alpha in [0, 1] has |offset + alpha drift| < reach and
// z0 + alpha dz < z. The first set is an open interval (a convex quadratic below a level), the
// second a half-line; touching at a single instant counts as apart.
inline bool near_and_low(const Vec3& offset, const Vec3& drift, double reach, double z0, double dz,
                         double z) {
  const double a = drift.squaredNorm();
  const double half_b = offset.dot(drift);
  const double c = offset.squaredNorm() - reach * reach;
  double near_lo = 0, near_hi = 1;
  if (a <= 0) {
    if (c >= 0) return false;
  } else {
    const double discriminant = half_b * half_b - a * c;
    if (discriminant <= 0) return false;
    const double root = std::sqrt(discriminant);
    near_lo = std::max(0.0, (-half_b - root) / a);
    near_hi = std::min(1.0, (-half_b + root) / a);
  }
  double low_lo = 0, low_hi = 1;
  if (dz == 0) {
    if (z0 >= z) return false;
  } else if (dz > 0) {
    low_hi = std::min(1.0, (z - z0) / dz);
  } else {
    low_lo = std::max(0.0, (z - z0) / dz);
  }
  return std::max(near_lo, low_lo) < std::min(near_hi, low_hi);
}

}  // namespace body_detail

// The two bodies at pa and pb keep `margin` beyond touching.
inline bool bodies_apart(const RobotBody& a, const Vec3& pa, const RobotBody& b, const Vec3& pb,
                         double margin = 0) {
  using body_detail::horizontal;
  const double reach = a.radius + b.radius + margin;
  if (a.kind == RobotKind::multirotor && b.kind == RobotKind::multirotor)
    return (pa - pb).squaredNorm() >= reach * reach;
  if (horizontal(pa - pb).squaredNorm() >= reach * reach) return true;
  if (a.kind == RobotKind::ground && b.kind == RobotKind::ground) return false;
  const bool a_flies = a.kind == RobotKind::multirotor;
  const RobotBody& flyer = a_flies ? a : b;
  const RobotBody& rover = a_flies ? b : a;
  return (a_flies ? pa : pb).z() >= body_detail::overflight_z(flyer, rover, margin);
}

// The same all along synchronous straight moves a0 -> a1 and b0 -> b1 (exact).
inline bool bodies_swept_apart(const RobotBody& a, const Vec3& a0, const Vec3& a1,
                               const RobotBody& b, const Vec3& b0, const Vec3& b1,
                               double margin = 0) {
  using body_detail::horizontal;
  const double reach = a.radius + b.radius + margin;
  const Vec3 offset = a0 - b0;
  const Vec3 drift = (a1 - a0) - (b1 - b0);
  const auto closest2 = [&](const Vec3& o, const Vec3& d) {
    const double d2 = d.squaredNorm();
    const double alpha = d2 > 0 ? std::clamp(-o.dot(d) / d2, 0.0, 1.0) : 0.0;
    return (o + alpha * d).squaredNorm();
  };
  if (a.kind == RobotKind::multirotor && b.kind == RobotKind::multirotor)
    return closest2(offset, drift) >= reach * reach;
  const Vec3 flat_offset = horizontal(offset), flat_drift = horizontal(drift);
  if (closest2(flat_offset, flat_drift) >= reach * reach) return true;
  if (a.kind == RobotKind::ground && b.kind == RobotKind::ground) return false;
  const bool a_flies = a.kind == RobotKind::multirotor;
  const Vec3& f0 = a_flies ? a0 : b0;
  const Vec3& f1 = a_flies ? a1 : b1;
  const double z = body_detail::overflight_z(a_flies ? a : b, a_flies ? b : a, margin);
  return !body_detail::near_and_low(flat_offset, flat_drift, reach, f0.z(), f1.z() - f0.z(), z);
}

// The same along two flown pieces of one interval (plan_reference.hpp). Exact between two
// multirotors and between two ground robots; with one of each, clear when the pieces keep apart
// horizontally or the multirotor's piece stays above the overflight height throughout
// (conservative where it passes over the robot's edge while climbing).
inline bool bodies_pieces_apart(const RobotBody& a, const ReferencePiece& pa, const RobotBody& b,
                                const ReferencePiece& pb, double margin = 0) {
  using body_detail::horizontal;
  const double reach = a.radius + b.radius + margin;
  if (a.kind == RobotKind::multirotor && b.kind == RobotKind::multirotor)
    return pieces_clear(pa, pb, reach * reach);
  const auto flat = [](const ReferencePiece& p) {
    return ReferencePiece{horizontal(p.before), horizontal(p.at), horizontal(p.after)};
  };
  if (pieces_clear(flat(pa), flat(pb), reach * reach)) return true;
  if (a.kind == RobotKind::ground && b.kind == RobotKind::ground) return false;
  const bool a_flies = a.kind == RobotKind::multirotor;
  const ReferencePiece& flown = a_flies ? pa : pb;
  const double z = body_detail::overflight_z(a_flies ? a : b, a_flies ? b : a, margin);
  // The piece's z is the quadratic Bezier through start, at and end: its least value over [0, 1].
  const double z0 = 0.5 * (flown.before.z() + flown.at.z());
  const double z1 = flown.at.z();
  const double z2 = 0.5 * (flown.at.z() + flown.after.z());
  double lowest = std::min(z0, z2);
  const double curvature = z0 - 2 * z1 + z2;
  if (curvature > 0) {
    const double u = (z0 - z1) / curvature;
    if (u > 0 && u < 1) lowest = std::min(lowest, flown.position(u).z());
  }
  return lowest >= z;
}

// How far apart two bodies are beyond touching (negative: overlapping by that much): the largest
// margin for which bodies_apart holds. A multirotor above a ground robot counts the larger of its
// horizontal room and its height above the robot's top plus its own radius.
inline double body_gap(const RobotBody& a, const Vec3& pa, const RobotBody& b, const Vec3& pb) {
  using body_detail::horizontal;
  const double radii = a.radius + b.radius;
  if (a.kind == RobotKind::multirotor && b.kind == RobotKind::multirotor)
    return (pa - pb).norm() - radii;
  const double beside = horizontal(pa - pb).norm() - radii;
  if (a.kind == RobotKind::ground && b.kind == RobotKind::ground) return beside;
  const bool a_flies = a.kind == RobotKind::multirotor;
  const double above =
      (a_flies ? pa : pb).z() - body_detail::overflight_z(a_flies ? a : b, a_flies ? b : a, 0);
  return std::max(beside, above);
}

// The least body_gap along synchronous straight moves a0 -> a1 and b0 -> b1. The gap is a convex
// function of the moves' fraction (a distance to a moving point, or the larger of one and a linear
// height), so a golden-section search finds its minimum; closed form between bodies of one kind.
inline double swept_body_gap(const RobotBody& a, const Vec3& a0, const Vec3& a1, const RobotBody& b,
                             const Vec3& b0, const Vec3& b1) {
  using body_detail::horizontal;
  const auto closest = [](const Vec3& offset, const Vec3& drift) {
    const double d2 = drift.squaredNorm();
    const double alpha = d2 > 0 ? std::clamp(-offset.dot(drift) / d2, 0.0, 1.0) : 0.0;
    return (offset + alpha * drift).norm();
  };
  const Vec3 offset = a0 - b0, drift = (a1 - a0) - (b1 - b0);
  const double radii = a.radius + b.radius;
  if (a.kind == RobotKind::multirotor && b.kind == RobotKind::multirotor)
    return closest(offset, drift) - radii;
  if (a.kind == RobotKind::ground && b.kind == RobotKind::ground)
    return closest(horizontal(offset), horizontal(drift)) - radii;
  const auto gap_at = [&](double alpha) {
    return body_gap(a, a0 + alpha * (a1 - a0), b, b0 + alpha * (b1 - b0));
  };
  return convex_minimum(gap_at, 0, 1);
}

// The static obstacles as a ground robot's body, standing on `floor` up to `top`, meets them: each
// one reaching into that height becomes the upright prism of its widest cross-section there,
// spanning the whole height (a sphere's widest disc: conservative; boxes and cylinders exactly),
// and the rest are dropped. A robot in a plane of that height then keeps its radius from these
// exactly when its whole body keeps it from the obstacles (a table top it would drive under too).
inline std::vector<Obstacle> ground_footprints(const std::vector<Obstacle>& obstacles, double floor,
                                               double top) {
  std::vector<Obstacle> footprints;
  const auto reaches = [&](double z_min, double z_max) { return z_min <= top && z_max >= floor; };
  for (const Obstacle& obstacle : obstacles) {
    if (const auto* box = std::get_if<BoxObstacle>(&obstacle)) {
      if (!reaches(box->min.z(), box->max.z())) continue;
      BoxObstacle prism = *box;
      prism.min.z() = floor;
      prism.max.z() = top;
      footprints.emplace_back(prism);
    } else if (const auto* cylinder = std::get_if<CylinderObstacle>(&obstacle)) {
      if (!reaches(cylinder->z_min, cylinder->z_max)) continue;
      footprints.emplace_back(CylinderObstacle{cylinder->center, cylinder->radius, floor, top});
    } else if (const auto* sphere = std::get_if<SphereObstacle>(&obstacle)) {
      const double dz = sphere->center.z() - std::clamp(sphere->center.z(), floor, top);
      if (std::abs(dz) >= sphere->radius) continue;
      const double widest = std::sqrt(sphere->radius * sphere->radius - dz * dz);
      footprints.emplace_back(CylinderObstacle{sphere->center.head<2>(), widest, floor, top});
    }
  }
  return footprints;
}

}  // namespace lf::world
