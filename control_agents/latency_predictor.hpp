// Latency compensation: a pose reaches the agent some time after it was taken, and the estimate
// at that time is carried forward to now on the accelerations the agent's own commands gave
// since, not on the Kalman filter's acceleration, which lags behind a change of command (a
// robot told to brake would be seen going on towards what it brakes for).
// Maths: the Smith predictor (O. J. M. Smith, "Closer control of loops with dead time",
// Chemical Engineering Progress 53(5), 1957) on a double integrator, the acceleration held
// between commands.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>

#include "control_agents/state_estimator.hpp"
#include "fleet_api/robot_messages.hpp"

namespace lf::control {

class LatencyPredictor {
 public:
  // From t on, the model's acceleration is `acceleration` (until the next call). Times must not
  // go back; an earlier one is ignored.
  void record(fleet::TimeNs t, const Eigen::Vector3d& acceleration);
  // Forget the history (after a blind spell or a restart of the estimate).
  void clear() { count_ = 0; }

  // The estimate `measured` at `stamp` (the newest pose's time) carried to `now` on the recorded
  // accelerations: its position, velocity and acceleration (yaw is left as it is). Where the
  // history does not reach back to a time, the measured acceleration stands in. Returns `measured`
  // unchanged when now <= stamp.
  EstimatedState predict(const EstimatedState& measured, fleet::TimeNs stamp,
                         fleet::TimeNs now) const;

 private:
  struct Sample {
    fleet::TimeNs time = 0;
    Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  };
  // 0.64 s at 100 Hz: longer than any latency the estimator accepts a pose with.
  static constexpr std::size_t kCapacity = 64;
  const Sample& sample(std::size_t i) const;  // 0 is the oldest kept

  std::array<Sample, kCapacity> samples_{};
  std::size_t next_ = 0;   // where the next sample goes
  std::size_t count_ = 0;  // samples kept
};

}  // namespace lf::control
