#include "sim_fleet/motion_capture.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

namespace lf::sim {

MotionCapture::MotionCapture(const MotionCaptureParams& params, fleet::TimeNs start,
                             std::uint64_t seed)
    : params_(params),
      period_(static_cast<fleet::TimeNs>(std::llround(1e9 / params.rate_hz))),
      next_sample_(start),
      rng_(seed) {
  if (!(params.rate_hz > 0.0) || period_ <= 0) {
    throw std::invalid_argument("motion capture: rate_hz must be positive");
  }
  if (params.latency < 0 || params.position_std < 0.0 || params.orientation_std < 0.0) {
    throw std::invalid_argument("motion capture: latency and noise must not be negative");
  }
}

Eigen::Vector3d MotionCapture::standard_normal3() {
  const double x = normal_(rng_);
  const double y = normal_(rng_);
  const double z = normal_(rng_);
  return {x, y, z};
}

void MotionCapture::add_noise(fleet::Pose& pose) {
  pose.position += params_.position_std * standard_normal3();
  const Eigen::Vector3d error = params_.orientation_std * standard_normal3();
  const double angle = error.norm();
  if (angle > 0.0) {
    // A small rotation in the body frame, as a marker-fit error would be.
    pose.orientation =
        (pose.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(angle, error / angle)))
            .normalized();
  }
}

void MotionCapture::measure(fleet::TimeNs now, std::vector<fleet::Pose> truth) {
  for (fleet::Pose& pose : truth) {
    pose.stamp = now;
    add_noise(pose);
    undelivered_.push_back(std::move(pose));
  }
  while (next_sample_ <= now) next_sample_ += period_;
}

std::vector<fleet::Pose> MotionCapture::take_delivered(fleet::TimeNs now) {
  std::vector<fleet::Pose> delivered;
  // Stamps only grow, so the deliverable samples are a prefix of the queue.
  while (!undelivered_.empty() && undelivered_.front().stamp + params_.latency <= now) {
    delivered.push_back(std::move(undelivered_.front()));
    undelivered_.pop_front();
  }
  return delivered;
}

}  // namespace lf::sim
