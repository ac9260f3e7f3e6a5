#include "sim_fleet/pose_loss.hpp"

#include <stdexcept>

#include "sim_fleet/seed_streams.hpp"

namespace lf::sim {

PoseLoss::PoseLoss(double fraction, std::uint64_t seed, const std::vector<std::string>& robots)
    : fraction_(fraction) {
  if (!(fraction >= 0 && fraction < 1)) {
    throw std::invalid_argument("pose loss: the fraction must be in [0, 1)");
  }
  for (std::size_t i = 0; i < robots.size(); ++i) {
    streams_.emplace(robots[i], std::mt19937_64(stream_seed(seed, SeedStream::pose_loss, i)));
  }
}

std::vector<fleet::Pose> PoseLoss::filter(std::vector<fleet::Pose> poses) {
  if (fraction_ == 0) return poses;  // nothing drawn: a run without loss costs nothing
  std::bernoulli_distribution lost(fraction_);
  std::vector<fleet::Pose> kept;
  kept.reserve(poses.size());
  for (fleet::Pose& pose : poses) {
    const auto stream = streams_.find(pose.robot);
    if (stream != streams_.end() && lost(stream->second)) {
      ++dropped_;
      continue;
    }
    kept.push_back(std::move(pose));
  }
  return kept;
}

}  // namespace lf::sim
