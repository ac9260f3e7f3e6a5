// A motion-capture system: samples every robot's pose at a fixed rate with Gaussian position
// noise and a Gaussian rotation-vector orientation error, and delivers each sample `latency` later.
#pragma once

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

#include "fleet_api/robot_messages.hpp"

namespace lf::sim {

struct MotionCaptureParams {
  double rate_hz = 100.0;
  double position_std = 0.001;     // m, each axis
  double orientation_std = 0.003;  // rad, each axis of the error rotation vector
  fleet::TimeNs latency = 10'000'000;
};

class MotionCapture {
 public:
  MotionCapture(const MotionCaptureParams& params, fleet::TimeNs start, std::uint64_t seed);

  // Whether a sample is due at `now`: the first instant start + k / rate not yet taken.
  bool due(fleet::TimeNs now) const { return now >= next_sample_; }

  // Takes the sample of `truth` (the true poses at `now`): adds noise and stamps it `now`; it is
  // delivered once the clock reaches now + latency. The stamp is the true state's time, so a
  // rate that does not divide the simulator's step gives jittered, but truthful, stamps.
  void measure(fleet::TimeNs now, std::vector<fleet::Pose> truth);

  // The samples whose latency has passed at `now`, oldest first; each is handed out once. The
  // queue of undelivered samples is the short history that the latency needs.
  std::vector<fleet::Pose> take_delivered(fleet::TimeNs now);

  fleet::TimeNs period() const { return period_; }
  const MotionCaptureParams& params() const { return params_; }

 private:
  void add_noise(fleet::Pose& pose);
  Eigen::Vector3d standard_normal3();

  MotionCaptureParams params_;
  fleet::TimeNs period_;
  fleet::TimeNs next_sample_;
  std::deque<fleet::Pose> undelivered_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace lf::sim
