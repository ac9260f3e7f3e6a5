// How far along one straight leg of a walk a walker is after t seconds: it speeds up from the
// speed it starts the leg with, cruises, and slows to the speed it ends it with, at a bounded rate.
#pragma once

#include <vector>

namespace lf::sim {

// One leg of `length` m, entered at `start_speed` and left at `end_speed` (both at most
// `cruise_speed`, and reachable from each other within the leg at `acceleration`), cruising at
// `cruise_speed` where the leg is long enough: a trapezoidal speed profile. An acceleration of 0
// changes speed at once: the whole leg at cruise speed, whatever the corners' speeds.
class WalkingLeg {
 public:
  WalkingLeg(double length, double start_speed, double end_speed, double cruise_speed,
             double acceleration);

  double length() const { return length_; }
  double duration() const { return speed_up_s_ + cruise_s_ + slow_down_s_; }
  double distance_at(double t) const;  // m from the leg's start, t clamped to [0, duration]
  double speed_at(double t) const;     // m/s along the leg

 private:
  double length_;
  double start_speed_;
  double end_speed_;
  double peak_speed_;
  double acceleration_;
  double speed_up_s_ = 0;
  double cruise_s_ = 0;
  double slow_down_s_ = 0;
};

// Speeds at the corners of a closed walk (corner i starts leg i, leg i ends at corner i + 1):
// a walker takes corner i at speed cos(turn) (0 from a right angle on; a leg of no length stops
// it), then slower where `acceleration` could not reach or leave that speed within a leg; with an
// acceleration of 0, all at `speed`. Sizes of `lengths` and `turn_cosines` agree.
std::vector<double> corner_speeds(const std::vector<double>& lengths,
                                  const std::vector<double>& turn_cosines, double speed,
                                  double acceleration);

}  // namespace lf::sim
