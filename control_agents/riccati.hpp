// Infinite-horizon discrete algebraic Riccati equation P = A'PA - A'PB (R + B'PB)^-1 B'PA + Q.
// Maths: structure-preserving doubling algorithm (quadratic convergence), result then verified.
#pragma once

#include <Eigen/Core>
#include <string>

namespace lf::control {

struct RiccatiOptions {
  int max_iterations = 100;
  double tolerance = 1e-13;          // relative change of P between doublings
  double residual_tolerance = 1e-8;  // relative residual of the equation at the solution
};

struct RiccatiSolution {
  bool ok = false;
  std::string message;  // why it failed, empty when ok
  Eigen::MatrixXd p;    // the stabilising solution
  Eigen::MatrixXd k;    // the gain (R + B'PB)^-1 B'PA, so that u = -K x
  int iterations = 0;
  double residual = 0;         // |equation residual| / max(1, |P|), Frobenius norms
  double spectral_radius = 0;  // of A - B K; below 1 when ok
};

// Fails (ok false, with a message) on mismatched sizes, non-finite input, Q not symmetric
// positive semi-definite, R not symmetric positive definite, no convergence, or a result that
// does not satisfy the equation or does not stabilise the loop.
RiccatiSolution solve_discrete_riccati(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                       const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                       const RiccatiOptions& options = {});

// max |eigenvalue|.
double spectral_radius(const Eigen::MatrixXd& m);

}  // namespace lf::control
