#include "control_agents/error_model.hpp"

#include "control_agents/zoh_discretisation.hpp"

namespace lf::control {

ErrorModel continuous_error_model() {
  ErrorModel model{StateMatrix::Zero(), InputMatrix::Zero()};
  model.a.block<3, 3>(0, 3).setIdentity();  // dp/dt = v
  model.b.block<3, 3>(3, 0).setIdentity();  // dv/dt = a
  model.b(6, 3) = 1;                        // dyaw/dt = yaw rate
  return model;
}

ErrorModel discrete_error_model(double dt) {
  const ErrorModel continuous = continuous_error_model();
  const DiscreteLinearModel discrete = discretise_zoh(continuous.a, continuous.b, dt);
  return {discrete.a, discrete.b};
}

}  // namespace lf::control
