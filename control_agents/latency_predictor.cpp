#include "control_agents/latency_predictor.hpp"

#include <algorithm>

namespace lf::control {

void LatencyPredictor::record(fleet::TimeNs t, const Eigen::Vector3d& acceleration) {
  if (count_ > 0 && t < sample(count_ - 1).time) return;
  if (count_ > 0 && t == sample(count_ - 1).time) {
    samples_[(next_ + kCapacity - 1) % kCapacity].acceleration = acceleration;
    return;
  }
  samples_[next_] = {t, acceleration};
  next_ = (next_ + 1) % kCapacity;
  count_ = std::min(count_ + 1, kCapacity);
}

const LatencyPredictor::Sample& LatencyPredictor::sample(std::size_t i) const {
  return samples_[(next_ + kCapacity - count_ + i) % kCapacity];
}

EstimatedState LatencyPredictor::predict(const EstimatedState& measured, fleet::TimeNs stamp,
                                         fleet::TimeNs now) const {
  if (now <= stamp) return measured;
  EstimatedState state = measured;
  // The acceleration in effect at the stamp: the newest sample at or before it.
  std::size_t i = 0;
  while (i < count_ && sample(i).time <= stamp) ++i;
  Eigen::Vector3d acceleration = i > 0 ? sample(i - 1).acceleration : measured.acceleration;
  fleet::TimeNs from = stamp;
  const auto carry = [&](fleet::TimeNs to) {
    const double s = fleet::seconds(to - from);
    state.position += state.velocity * s + 0.5 * acceleration * s * s;
    state.velocity += acceleration * s;
    from = to;
  };
  for (; i < count_ && sample(i).time < now; ++i) {
    carry(sample(i).time);
    acceleration = sample(i).acceleration;
  }
  carry(now);
  state.acceleration = acceleration;
  return state;
}

}  // namespace lf::control
