// State regulator: u = -K x + k_ff a_ref on the error state of error_model.hpp.
// Maths: discrete LQR, K from the infinite-horizon DARE at the loop's step (LF paper, Freyja).
#pragma once

#include <Eigen/Core>
#include <string>

#include "control_agents/error_model.hpp"

namespace lf::control {

using GainMatrix = Eigen::Matrix<double, kControlInputs, kErrorStates>;

// Per-step (not dt-scaled) weights of sum_k x'Qx + u'Ru.
StateWeights default_state_weights();  // diag(1, 1, 8, 0.01, 0.01, 0.1, 1)
InputWeights default_input_weights();  // diag(0.8, 0.8, 0.8, 1)

struct LqrDesign {
  bool ok = false;
  std::string message;  // the Riccati solver's reason when not ok
  GainMatrix gain = GainMatrix::Zero();
  int iterations = 0;
  double spectral_radius = 0;  // of A - BK
};

LqrDesign design_lqr(double dt, const StateWeights& q, const InputWeights& r);

class LqrRegulator {
 public:
  LqrRegulator(const GainMatrix& gain, double feedforward_gain);

  // error = estimate - reference; the reference's acceleration is fed forward.
  ControlInput control(const ErrorState& error,
                       const Eigen::Vector3d& reference_acceleration) const;
  const GainMatrix& gain() const { return gain_; }

 private:
  GainMatrix gain_;
  double feedforward_gain_;
};

}  // namespace lf::control
