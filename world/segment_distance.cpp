// Exact distances from points and straight segments to the analytic obstacle primitives.
// Segments: the distance to a convex solid is convex along a segment, so a golden-section search
// on the segment parameter finds its minimum; spheres have a closed form.
#include "world/segment_distance.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "base/overloaded.hpp"

namespace lf::world::validation {
namespace {

using base::Overloaded;

double distance_to(const SphereObstacle& sphere, const Vec3& p) {
  return std::max((p - sphere.center).norm() - sphere.radius, 0.0);
}

double distance_to(const CylinderObstacle& cylinder, const Vec3& p) {
  const double radial = (p.head<2>() - cylinder.center).norm() - cylinder.radius;
  const double axial = std::max(cylinder.z_min - p.z(), p.z() - cylinder.z_max);
  return std::hypot(std::max(radial, 0.0), std::max(axial, 0.0));
}

double distance_to(const BoxObstacle& box, const Vec3& p) {
  const Vec3 excess = (box.min - p).cwiseMax(p - box.max).cwiseMax(0.0);
  return excess.norm();
}

Vec3 point_on_segment(const Vec3& a, const Vec3& b, double t) {
  return (1 - t) * a + t * b;
}

// Closest approach of segment a-b to a point: the projection parameter clamped to [0, 1].
double segment_point_distance(const Vec3& a, const Vec3& b, const Vec3& p) {
  const Vec3 direction = b - a;
  const double length_squared = direction.squaredNorm();
  const double t =
      length_squared > 0 ? std::clamp((p - a).dot(direction) / length_squared, 0.0, 1.0) : 0.0;
  return (point_on_segment(a, b, t) - p).norm();
}

double segment_distance_to(const SphereObstacle& sphere, const Vec3& a, const Vec3& b) {
  return std::max(segment_point_distance(a, b, sphere.center) - sphere.radius, 0.0);
}

// Golden-section search for the minimum of a convex f on [0, 1]; returns the smallest value it
// evaluated, which is an upper bound within |b - a| * 1e-10 of the true minimum.
template <class F>
double minimize_convex_on_unit_interval(F f) {
  constexpr double kInverseGoldenRatio = 0.6180339887498949;
  constexpr double kParameterTolerance = 1e-10;
  double lo = 0;
  double hi = 1;
  double left = hi - kInverseGoldenRatio * (hi - lo);
  double right = lo + kInverseGoldenRatio * (hi - lo);
  double f_left = f(left);
  double f_right = f(right);
  double best = std::min({f(0.0), f(1.0), f_left, f_right});
  while (hi - lo > kParameterTolerance && best > 0) {
    if (f_left <= f_right) {  // convexity puts a minimiser in [lo, right]
      hi = right;
      right = left;
      f_right = f_left;
      left = hi - kInverseGoldenRatio * (hi - lo);
      f_left = f(left);
      best = std::min(best, f_left);
    } else {  // a minimiser lies in [left, hi]
      lo = left;
      left = right;
      f_left = f_right;
      right = lo + kInverseGoldenRatio * (hi - lo);
      f_right = f(right);
      best = std::min(best, f_right);
    }
  }
  return best;
}

template <class Shape>
double segment_distance_to(const Shape& shape, const Vec3& a, const Vec3& b) {
  if (a == b) return distance_to(shape, a);
  return minimize_convex_on_unit_interval(
      [&](double t) { return distance_to(shape, point_on_segment(a, b, t)); });
}

std::pair<Vec3, Vec3> bounds_of(const SphereObstacle& sphere) {
  const Vec3 extent = Vec3::Constant(sphere.radius);
  return {sphere.center - extent, sphere.center + extent};
}

std::pair<Vec3, Vec3> bounds_of(const CylinderObstacle& cylinder) {
  const Vec2 extent = Vec2::Constant(cylinder.radius);
  const Vec2 low = cylinder.center - extent;
  const Vec2 high = cylinder.center + extent;
  return {Vec3(low.x(), low.y(), cylinder.z_min), Vec3(high.x(), high.y(), cylinder.z_max)};
}

std::pair<Vec3, Vec3> bounds_of(const BoxObstacle& box) {
  return {box.min, box.max};
}

}  // namespace

double point_distance(const Obstacle& obstacle, const Vec3& p) {
  return std::visit([&](const auto& shape) { return distance_to(shape, p); }, obstacle);
}

double segment_distance(const Obstacle& obstacle, const Vec3& a, const Vec3& b) {
  return std::visit([&](const auto& shape) { return segment_distance_to(shape, a, b); }, obstacle);
}

bool bounds_separated(const Obstacle& obstacle, const Vec3& a, const Vec3& b, double margin) {
  const auto [low, high] = std::visit([](const auto& shape) { return bounds_of(shape); }, obstacle);
  const Vec3 segment_low = a.cwiseMin(b) - Vec3::Constant(margin);
  const Vec3 segment_high = a.cwiseMax(b) + Vec3::Constant(margin);
  return (segment_high.array() < low.array()).any() || (segment_low.array() > high.array()).any();
}

std::string kind_name(const Obstacle& obstacle) {
  return std::visit(Overloaded{[](const SphereObstacle&) { return "sphere"; },
                               [](const CylinderObstacle&) { return "cylinder"; },
                               [](const BoxObstacle&) { return "box"; }},
                    obstacle);
}

}  // namespace lf::world::validation
