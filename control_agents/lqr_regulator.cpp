#include "control_agents/lqr_regulator.hpp"

#include "control_agents/riccati.hpp"

namespace lf::control {

StateWeights default_state_weights() {
  return (ErrorState() << 1, 1, 8, 0.01, 0.01, 0.1, 1).finished().asDiagonal();
}

InputWeights default_input_weights() {
  return Eigen::Vector4d(0.8, 0.8, 0.8, 1).asDiagonal();
}

LqrDesign design_lqr(double dt, const StateWeights& q, const InputWeights& r) {
  LqrDesign design;
  if (!(dt > 0)) {
    design.message = "the loop step must be positive";
    return design;
  }
  const ErrorModel model = discrete_error_model(dt);
  const RiccatiSolution solution = solve_discrete_riccati(model.a, model.b, q, r);
  design.ok = solution.ok;
  design.message = solution.message;
  design.iterations = solution.iterations;
  design.spectral_radius = solution.spectral_radius;
  if (solution.ok) design.gain = solution.k;
  return design;
}

LqrRegulator::LqrRegulator(const GainMatrix& gain, double feedforward_gain)
    : gain_(gain), feedforward_gain_(feedforward_gain) {}

ControlInput LqrRegulator::control(const ErrorState& error,
                                   const Eigen::Vector3d& reference_acceleration) const {
  ControlInput u = -gain_ * error;
  u.head<3>() += feedforward_gain_ * reference_acceleration;
  return u;
}

}  // namespace lf::control
