#include "clients/missiond/target_path.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace lf::missions {

TargetPath::TargetPath(const Region& region, double margin, double speed)
    : centre_(region.centre()), amplitude_(Vec3::Zero()), speed_(std::max(0.0, speed)) {
  amplitude_.x() = std::max(0.0, region.extent().x() / 2 - margin);
  amplitude_.y() = std::max(0.0, region.extent().y() / 2 - margin);
  constexpr int kPieces = 2000;  // the lap's length, summed over chords
  for (int i = 0; i < kPieces; ++i) {
    const double step = 2 * std::numbers::pi / kPieces;
    length_ += (point((i + 1) * step) - point(i * step)).norm();
  }
}

Vec3 TargetPath::point(double phase) const {
  return centre_ + Vec3(amplitude_.x() * std::sin(phase), amplitude_.y() * std::sin(2 * phase), 0);
}

Vec3 TargetPath::at(Seconds t) const {
  if (length_ <= 0) return centre_;
  return point(2 * std::numbers::pi * speed_ * t / length_);
}

}  // namespace lf::missions
