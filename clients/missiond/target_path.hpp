// The moving target of a following mission (the LF paper's "Target Following", simulated): a
// figure-eight Lissajous curve (x = sin p, y = sin 2p) filling a box, at a constant mean speed.
#pragma once

#include "clients/missiond/mission_region.hpp"
#include "clients/missiond/mission_types.hpp"

namespace lf::missions {

class TargetPath {
 public:
  // The curve fills `region` shrunk by `margin` in x and y (an axis with no room left stays at
  // the centre) at the region's mid height; it starts at the centre. `speed` in m/s, >= 0.
  TargetPath(const Region& region, double margin, double speed);

  Vec3 at(Seconds t) const;
  double length() const { return length_; }  // of one lap, m
  double speed() const { return speed_; }

 private:
  Vec3 point(double phase) const;

  Vec3 centre_;
  Vec3 amplitude_;
  double speed_;
  double length_ = 0;
};

}  // namespace lf::missions
