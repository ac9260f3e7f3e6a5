// Exact zero-order-hold discretisation of a linear model dx/dt = A x + B u over a step dt.
// Maths: exp([[A, B], [0, 0]] dt) = [[Ad, Bd], [0, I]], by scaling and squaring a Taylor series.
#pragma once

#include <Eigen/Core>

namespace lf::control {

Eigen::MatrixXd matrix_exponential(const Eigen::MatrixXd& m);

struct DiscreteLinearModel {
  Eigen::MatrixXd a;
  Eigen::MatrixXd b;
};

DiscreteLinearModel discretise_zoh(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b, double dt);

}  // namespace lf::control
