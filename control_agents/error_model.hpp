// The regulated linear model: error state x = [p(3), v(3), yaw], input u = [a(3), yaw rate].
// Maths: feed-forward-linearised double integrator per axis, single integrator in yaw (LF paper).
#pragma once

#include <Eigen/Core>

namespace lf::control {

inline constexpr int kErrorStates = 7;
inline constexpr int kControlInputs = 4;

using ErrorState = Eigen::Matrix<double, kErrorStates, 1>;
using ControlInput = Eigen::Matrix<double, kControlInputs, 1>;
using StateMatrix = Eigen::Matrix<double, kErrorStates, kErrorStates>;
using InputMatrix = Eigen::Matrix<double, kErrorStates, kControlInputs>;
using StateWeights = StateMatrix;
using InputWeights = Eigen::Matrix<double, kControlInputs, kControlInputs>;

struct ErrorModel {
  StateMatrix a;
  InputMatrix b;
};

// dx/dt = A x + B u.
ErrorModel continuous_error_model();
// x_{k+1} = A x_k + B u_k, exact for u held over dt.
ErrorModel discrete_error_model(double dt);

}  // namespace lf::control
