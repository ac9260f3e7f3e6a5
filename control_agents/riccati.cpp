#include "control_agents/riccati.hpp"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>
#include <cmath>

namespace lf::control {
namespace {

bool symmetric(const Eigen::MatrixXd& m) {
  return (m - m.transpose()).norm() <= 1e-12 * std::max(1.0, m.norm());
}

// Why the problem is ill-posed, or empty.
std::string input_problem(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                          const Eigen::MatrixXd& q, const Eigen::MatrixXd& r) {
  const Eigen::Index n = a.rows(), m = b.cols();
  if (a.cols() != n || b.rows() != n || q.rows() != n || q.cols() != n || r.rows() != m ||
      r.cols() != m || n == 0 || m == 0)
    return "matrix sizes do not match (A n x n, B n x m, Q n x n, R m x m)";
  if (!a.allFinite() || !b.allFinite() || !q.allFinite() || !r.allFinite())
    return "non-finite entry in A, B, Q or R";
  if (!symmetric(q) || !symmetric(r)) return "Q and R must be symmetric";
  if (Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(q).eigenvalues().minCoeff() <
      -1e-12 * std::max(1.0, q.norm()))
    return "Q must be positive semi-definite";
  if (Eigen::LLT<Eigen::MatrixXd>(r).info() != Eigen::Success) return "R must be positive definite";
  return {};
}

Eigen::MatrixXd riccati_gain(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                             const Eigen::MatrixXd& r, const Eigen::MatrixXd& p) {
  const Eigen::MatrixXd btp = b.transpose() * p;
  return (r + btp * b).ldlt().solve(btp * a);
}

double relative_residual(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                         const Eigen::MatrixXd& q, const Eigen::MatrixXd& p,
                         const Eigen::MatrixXd& k) {
  const Eigen::MatrixXd rhs = a.transpose() * p * (a - b * k) + q;
  return (rhs - p).norm() / std::max(1.0, p.norm());
}

}  // namespace

double spectral_radius(const Eigen::MatrixXd& m) {
  return Eigen::EigenSolver<Eigen::MatrixXd>(m, false).eigenvalues().cwiseAbs().maxCoeff();
}

RiccatiSolution solve_discrete_riccati(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                                       const Eigen::MatrixXd& q, const Eigen::MatrixXd& r,
                                       const RiccatiOptions& options) {
  RiccatiSolution solution;
  solution.message = input_problem(a, b, q, r);
  if (!solution.message.empty()) return solution;

  // Doubling: A_k, G_k = B R^-1 B' and H_k = Q; H_k tends to P (Chu et al., SDA).
  const Eigen::Index n = a.rows();
  const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd ak = a;
  Eigen::MatrixXd gk = b * r.llt().solve(b.transpose());
  Eigen::MatrixXd hk = q;
  bool converged = false;
  while (solution.iterations < options.max_iterations && !converged) {
    ++solution.iterations;
    const Eigen::PartialPivLU<Eigen::MatrixXd> w(identity + gk * hk);  // I + GH is never singular
    const Eigen::MatrixXd w_a = w.solve(ak);
    const Eigen::MatrixXd w_g = w.solve(gk);
    const Eigen::MatrixXd h_next = hk + ak.transpose() * hk * w_a;
    gk = gk + ak * w_g * ak.transpose();
    ak = ak * w_a;
    if (!h_next.allFinite()) {
      solution.message = "doubling diverged (non-finite iterate)";
      return solution;
    }
    converged = (h_next - hk).norm() <= options.tolerance * std::max(1.0, h_next.norm());
    hk = 0.5 * (h_next + h_next.transpose());  // keep it exactly symmetric
  }
  if (!converged) {
    solution.message = std::string("no convergence in ")
                           .append(std::to_string(options.max_iterations))
                           .append(" doublings: (A, B) not stabilisable or (A, Q) not detectable?");
    return solution;
  }
  solution.p = hk;
  solution.k = riccati_gain(a, b, r, hk);
  solution.residual = relative_residual(a, b, q, solution.p, solution.k);
  solution.spectral_radius = spectral_radius(a - b * solution.k);
  if (!(solution.residual <= options.residual_tolerance)) {
    solution.message = std::string("solution does not satisfy the equation (relative residual ")
                           .append(std::to_string(solution.residual))
                           .append(")");
  } else if (!(solution.spectral_radius < 1)) {
    solution.message = std::string("closed loop not stable (spectral radius of A - BK ")
                           .append(std::to_string(solution.spectral_radius))
                           .append("): (A, Q) not detectable?");
  } else {
    solution.ok = true;
  }
  return solution;
}

}  // namespace lf::control
