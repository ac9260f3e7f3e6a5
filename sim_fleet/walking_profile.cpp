#include "sim_fleet/walking_profile.hpp"

#include <algorithm>
#include <cmath>

namespace lf::sim {

WalkingLeg::WalkingLeg(double length, double start_speed, double end_speed, double cruise_speed,
                       double acceleration)
    : length_(std::max(0.0, length)),
      start_speed_(std::max(0.0, start_speed)),
      end_speed_(std::max(0.0, end_speed)),
      acceleration_(acceleration) {
  if (!(acceleration_ > 0)) {  // speed changes at once: the whole leg at cruise speed
    start_speed_ = end_speed_ = peak_speed_ = std::max(0.0, cruise_speed);
    if (length_ > 0 && peak_speed_ > 0) cruise_s_ = length_ / peak_speed_;
    return;
  }
  // The fastest the leg allows: speeding up and slowing down meet in the middle.
  const double meet = std::sqrt(acceleration_ * length_ +
                                0.5 * (start_speed_ * start_speed_ + end_speed_ * end_speed_));
  peak_speed_ = std::max({std::min(cruise_speed, meet), start_speed_, end_speed_});
  if (length_ <= 0 || peak_speed_ <= 0) return;
  speed_up_s_ = (peak_speed_ - start_speed_) / acceleration_;
  slow_down_s_ = (peak_speed_ - end_speed_) / acceleration_;
  const double ramps = 0.5 * (start_speed_ + peak_speed_) * speed_up_s_ +
                       0.5 * (peak_speed_ + end_speed_) * slow_down_s_;
  cruise_s_ = std::max(0.0, length_ - ramps) / peak_speed_;
}

double WalkingLeg::distance_at(double t) const {
  t = std::clamp(t, 0.0, duration());
  const double up = std::min(t, speed_up_s_);
  double distance = start_speed_ * up + 0.5 * acceleration_ * up * up;
  if (t <= speed_up_s_) return std::min(distance, length_);
  const double cruising = std::min(t - speed_up_s_, cruise_s_);
  distance += peak_speed_ * cruising;
  const double down = std::max(0.0, t - speed_up_s_ - cruise_s_);
  distance += peak_speed_ * down - 0.5 * acceleration_ * down * down;
  return std::min(distance, length_);
}

double WalkingLeg::speed_at(double t) const {
  if (t < 0 || t > duration() || length_ <= 0) return 0;
  if (t < speed_up_s_) return start_speed_ + acceleration_ * t;
  if (t < speed_up_s_ + cruise_s_) return peak_speed_;
  return std::max(end_speed_, peak_speed_ - acceleration_ * (t - speed_up_s_ - cruise_s_));
}

std::vector<double> corner_speeds(const std::vector<double>& lengths,
                                  const std::vector<double>& turn_cosines, double speed,
                                  double acceleration) {
  const std::size_t n = lengths.size();
  std::vector<double> corner(n, speed);
  if (!(acceleration > 0)) return corner;  // speed changes at once: no slowing down
  for (std::size_t i = 0; i < n; ++i) {
    const bool stops = lengths[i] <= 0 || lengths[(i + n - 1) % n] <= 0;
    corner[i] = stops ? 0.0 : speed * std::clamp(turn_cosines[i], 0.0, 1.0);
  }
  // A leg of length L changes v^2 by at most 2 a L either way; lowering one corner can only lower
  // its neighbours, so n + 1 passes round the loop settle it.
  for (std::size_t pass = 0; pass < n + 1; ++pass) {
    bool changed = false;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t next = (i + 1) % n;
      const double reach = 2 * acceleration * lengths[i];
      const double forward = std::sqrt(corner[i] * corner[i] + reach);
      const double backward = std::sqrt(corner[next] * corner[next] + reach);
      if (corner[next] > forward) {
        corner[next] = forward;
        changed = true;
      }
      if (corner[i] > backward) {
        corner[i] = backward;
        changed = true;
      }
    }
    if (!changed) break;
  }
  return corner;
}

}  // namespace lf::sim
