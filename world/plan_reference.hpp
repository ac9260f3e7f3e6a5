// What a plan means in continuous time, for the planner, the validator's tolerances and the
// robots alike: the uniform quadratic B-spline whose control points are the waypoints. It is the
// piecewise-linear path through waypoint k at k dt averaged over a sliding window of one step (a
// box filter), so its velocity is continuous and its acceleration on each piece is the second
// difference of the waypoints over dt^2. Maths: de Boor, "A Practical Guide to Splines", ch. IX.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>

namespace lf::world {

// The reference from (k - 1/2) dt to (k + 1/2) dt: the quadratic Bezier curve from the midpoint of
// waypoints k-1 and k, pulled towards waypoint k, to the midpoint of waypoints k and k+1. `u` runs
// from 0 to 1 over the piece. Before the first waypoint lies the one the robot's velocity gives
// (w_{-1} = w_0 - v_0 dt); after the last, the robot rests there (w_{K+1} = w_K).
struct ReferencePiece {
  Eigen::Vector3d before;  // w_{k-1}
  Eigen::Vector3d at;      // w_k
  Eigen::Vector3d after;   // w_{k+1}

  Eigen::Vector3d position(double u) const {
    const Eigen::Vector3d start = 0.5 * (before + at);
    const Eigen::Vector3d end = 0.5 * (at + after);
    return (1 - u) * (1 - u) * start + 2 * u * (1 - u) * at + u * u * end;
  }
  // Per step: divide by dt for m/s.
  Eigen::Vector3d velocity(double u) const { return (1 - u) * (at - before) + u * (after - at); }
  // Per step squared, constant over the piece: divide by dt^2 for m/s^2.
  Eigen::Vector3d second_difference() const { return before - 2 * at + after; }
  // How far the curve strays from the waypoints' straight path at the same time: at most an eighth
  // of the second difference, reached at the waypoint itself.
  double deviation_bound() const { return second_difference().norm() / 8; }
  // The curve from u = 1/2 on, as a piece of its own (de Casteljau's split; u runs over it twice
  // as fast): where a plan takes over at the waypoint's time, the earlier half is already flown.
  ReferencePiece later_half() const {
    const Eigen::Vector3d end = 0.5 * (at + after);
    const Eigen::Vector3d middle = 0.5 * (at + end);
    const Eigen::Vector3d start = position(0.5);
    return {2 * start - middle, middle, 2 * end - middle};
  }
};

namespace reference_detail {

// Real roots in (0, 1) of c3 u^3 + c2 u^2 + c1 u + c0, found by bisection between the cubic's own
// turning points, where it is monotone: robust for the near-degenerate cubics of nearly straight
// pieces, where closed forms lose their digits.
inline int cubic_roots_in_unit(double c3, double c2, double c1, double c0,
                               std::array<double, 3>& out) {
  const auto value = [&](double u) { return ((c3 * u + c2) * u + c1) * u + c0; };
  std::array<double, 4> bounds{0, 0, 0, 1};
  int count = 1;
  // Turning points: roots of 3 c3 u^2 + 2 c2 u + c1.
  const double a = 3 * c3, b = 2 * c2, c = c1;
  if (std::abs(a) > 1e-300) {
    const double discriminant = b * b - 4 * a * c;
    if (discriminant > 0) {
      const double root = std::sqrt(discriminant);
      double t0 = (-b - root) / (2 * a), t1 = (-b + root) / (2 * a);
      if (t0 > t1) std::swap(t0, t1);
      if (t0 > 0 && t0 < 1) bounds[count++] = t0;
      if (t1 > 0 && t1 < 1) bounds[count++] = t1;
    }
  } else if (std::abs(b) > 1e-300) {
    const double t = -c / b;
    if (t > 0 && t < 1) bounds[count++] = t;
  }
  bounds[count] = 1;
  int roots = 0;
  for (int i = 0; i < count; ++i) {
    double lo = bounds[i], hi = bounds[i + 1];
    double f_lo = value(lo);
    const double f_hi = value(hi);
    if ((f_lo > 0) == (f_hi > 0)) continue;
    for (int iteration = 0; iteration < 60 && hi - lo > 1e-12; ++iteration) {
      const double mid = 0.5 * (lo + hi);
      const double f_mid = value(mid);
      if ((f_mid > 0) == (f_lo > 0)) {
        lo = mid;
        f_lo = f_mid;
      } else {
        hi = mid;
      }
    }
    out[roots++] = 0.5 * (lo + hi);
  }
  return roots;
}

}  // namespace reference_detail

// Where a quadratic curve alpha + beta u + gamma u^2, u in [0, 1], comes closest to the origin,
// and its squared distance there. Exact: the squared norm is a quartic whose minimum lies at an
// end or at a real root of the cubic derivative. Of equal minima, the latest u is given.
struct QuadraticClosest {
  double u = 0;
  double squared_distance = 0;
};

inline QuadraticClosest closest_on_quadratic(const Eigen::Vector3d& alpha,
                                             const Eigen::Vector3d& beta,
                                             const Eigen::Vector3d& gamma) {
  QuadraticClosest best{0, alpha.squaredNorm()};
  const auto consider = [&](double u) {
    const double squared = (alpha + u * beta + u * u * gamma).squaredNorm();
    if (squared <= best.squared_distance) best = {u, squared};
  };
  // d/du |D|^2 / 2 = D . D' = 2 g.g u^3 + 3 b.g u^2 + (b.b + 2 a.g) u + a.b
  std::array<double, 3> roots{};
  const int count = reference_detail::cubic_roots_in_unit(
      2 * gamma.squaredNorm(), 3 * beta.dot(gamma), beta.squaredNorm() + 2 * alpha.dot(gamma),
      alpha.dot(beta), roots);
  for (int i = 0; i < count; ++i) consider(roots[i]);
  consider(1);
  return best;
}

// The least squared distance between two robots flying pieces of the same time interval: their
// offset is itself a quadratic Bezier curve.
inline double piece_squared_distance(const ReferencePiece& a, const ReferencePiece& b) {
  const Eigen::Vector3d start = 0.5 * ((a.before + a.at) - (b.before + b.at));
  const Eigen::Vector3d middle = a.at - b.at;
  const Eigen::Vector3d end = 0.5 * ((a.at + a.after) - (b.at + b.after));
  return closest_on_quadratic(start, 2 * (middle - start), start - 2 * middle + end)
      .squared_distance;
}

// Whether two robots flying pieces of the same interval stay at least sqrt(min_distance2) apart.
// Mostly settled without the cubic: the offset curve strays at most |gamma| / 4 from its chord.
inline bool pieces_clear(const ReferencePiece& a, const ReferencePiece& b, double min_distance2) {
  const Eigen::Vector3d start = 0.5 * ((a.before + a.at) - (b.before + b.at));
  const Eigen::Vector3d end = 0.5 * ((a.at + a.after) - (b.at + b.after));
  if (start.squaredNorm() < min_distance2 || end.squaredNorm() < min_distance2) return false;
  const Eigen::Vector3d gamma = start - 2 * (a.at - b.at) + end;
  const Eigen::Vector3d chord = end - start;
  const double chord2 = chord.squaredNorm();
  const double along = chord2 > 0 ? std::clamp(-start.dot(chord) / chord2, 0.0, 1.0) : 0.0;
  const double chord_distance = (start + along * chord).norm() - gamma.norm() / 4;
  if (chord_distance > 0 && chord_distance * chord_distance >= min_distance2) return true;
  return piece_squared_distance(a, b) >= min_distance2;
}

}  // namespace lf::world
