// The least value of a convex function of one variable on an interval, by golden-section search
// (Kiefer, "Sequential minimax search for a maximum", 1953): the swept gaps between bodies and
// between a robot and a moving person are convex in time, so this finds their closest approach.
#pragma once

#include <algorithm>

namespace lf::world {

template <class Function>
double convex_minimum(const Function& f, double lo, double hi) {
  constexpr double kInverseGolden = 0.6180339887498949;
  for (int iteration = 0; iteration < 60 && hi - lo > 1e-12; ++iteration) {
    const double left = hi - kInverseGolden * (hi - lo), right = lo + kInverseGolden * (hi - lo);
    if (f(left) < f(right))
      hi = right;
    else
      lo = left;
  }
  return std::min({f(lo), f(hi), f(0.5 * (lo + hi))});
}

}  // namespace lf::world
