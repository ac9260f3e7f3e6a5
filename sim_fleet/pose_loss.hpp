// Lost motion-capture samples (lf-sim --pose-loss): each pose is dropped with a fixed probability,
// independently per robot and sample. Every robot draws from a stream of its own
// (SeedStream::pose_loss + its index), so whether a robot's k-th sample is lost depends on the
// seed, the robot and k alone: not on the timing, the other robots or any other random stream.
#pragma once

#include <cstddef>
#include <cstdint>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include "fleet_api/robot_messages.hpp"

namespace lf::sim {

class PoseLoss {
 public:
  // `fraction` in [0, 1) (throws std::invalid_argument otherwise); `robots`: the fleet's ids in
  // its order, which gives each its stream.
  PoseLoss(double fraction, std::uint64_t seed, const std::vector<std::string>& robots);

  // The poses that get through, in their order. A robot the fleet does not have is never dropped.
  std::vector<fleet::Pose> filter(std::vector<fleet::Pose> poses);

  double fraction() const { return fraction_; }
  std::size_t dropped() const { return dropped_; }

 private:
  double fraction_;
  std::unordered_map<std::string, std::mt19937_64> streams_;
  std::size_t dropped_ = 0;
};

}  // namespace lf::sim
