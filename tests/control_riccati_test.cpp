// The discrete Riccati solver and LQR design: the reference gains at 50 Hz, stability, the exact
// ZOH model, scalar closed forms, and clear failures for ill-posed problems.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <stdexcept>

#include "control_agents/control_agent.hpp"
#include "control_agents/error_model.hpp"
#include "control_agents/lqr_regulator.hpp"
#include "control_agents/riccati.hpp"
#include "control_agents/zoh_discretisation.hpp"

namespace lf::control {
namespace {

TEST(ControlRiccati, GainsAt50HzMatchTheReference) {
  const LqrDesign design = design_lqr(1.0 / 50, default_state_weights(), default_input_weights());
  ASSERT_TRUE(design.ok) << design.message;
  const GainMatrix& k = design.gain;
  for (int axis = 0; axis < 2; ++axis) {
    EXPECT_NEAR(k(axis, axis), 1.101, 1e-3);
    EXPECT_NEAR(k(axis, axis + 3), 1.488, 1e-3);
  }
  EXPECT_NEAR(k(2, 2), 3.083, 1e-3);
  EXPECT_NEAR(k(2, 5), 2.507, 1e-3);
  EXPECT_NEAR(k(3, 6), 0.990, 1e-3);
  // Diagonal weights keep the axes decoupled.
  GainMatrix coupling = k;
  for (int axis = 0; axis < 3; ++axis) coupling(axis, axis) = coupling(axis, axis + 3) = 0;
  coupling(3, 6) = 0;
  EXPECT_LT(coupling.cwiseAbs().maxCoeff(), 1e-9);
}

TEST(ControlRiccati, ClosedLoopIsStableAtTypicalRates) {
  for (const double rate : {50.0, 100.0, 200.0, 1000.0}) {
    const double dt = 1 / rate;
    const LqrDesign design = design_lqr(dt, default_state_weights(), default_input_weights());
    ASSERT_TRUE(design.ok) << rate << " Hz: " << design.message;
    const ErrorModel model = discrete_error_model(dt);
    const StateMatrix closed_loop = model.a - model.b * design.gain;
    const auto eigenvalues = Eigen::EigenSolver<StateMatrix>(closed_loop).eigenvalues();
    for (int i = 0; i < kErrorStates; ++i)
      EXPECT_LT(std::abs(eigenvalues(i)), 1.0) << rate << " Hz, eigenvalue " << i;
    EXPECT_LT(design.iterations, 30) << "doubling should converge quadratically";
  }
}

TEST(ControlRiccati, SolutionSatisfiesTheEquation) {
  const double dt = 0.02;
  const ErrorModel model = discrete_error_model(dt);
  const Eigen::MatrixXd a = model.a, b = model.b, q = default_state_weights(),
                        r = default_input_weights();
  const RiccatiSolution solution = solve_discrete_riccati(a, b, q, r);
  ASSERT_TRUE(solution.ok) << solution.message;
  const Eigen::MatrixXd& p = solution.p;
  const Eigen::MatrixXd gain = (r + b.transpose() * p * b).inverse() * b.transpose() * p * a;
  const Eigen::MatrixXd rhs = a.transpose() * p * a - a.transpose() * p * b * gain + q;
  EXPECT_LT((rhs - p).norm() / p.norm(), 1e-10);
  EXPECT_LT((p - p.transpose()).norm(), 1e-9);
  EXPECT_GT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p).eigenvalues().minCoeff(), 0);
  EXPECT_LT(solution.spectral_radius, 1);
}

TEST(ControlRiccati, ScalarIntegratorMatchesClosedForm) {
  // x+ = x + dt u: P = (q dt^2 + sqrt(q^2 dt^4 + 4 q r dt^2)) / (2 dt^2), K = dt P / (r + dt^2 P).
  for (const double dt : {0.01, 0.02, 0.1}) {
    const double q = 2, r = 0.5;
    const RiccatiSolution solution = solve_discrete_riccati(
        Eigen::MatrixXd::Constant(1, 1, 1), Eigen::MatrixXd::Constant(1, 1, dt),
        Eigen::MatrixXd::Constant(1, 1, q), Eigen::MatrixXd::Constant(1, 1, r));
    ASSERT_TRUE(solution.ok) << solution.message;
    const double dt2 = dt * dt;
    const double p = (q * dt2 + std::sqrt(q * q * dt2 * dt2 + 4 * q * r * dt2)) / (2 * dt2);
    EXPECT_NEAR(solution.p(0, 0), p, 1e-9 * p);
    EXPECT_NEAR(solution.k(0, 0), dt * p / (r + dt2 * p), 1e-9);
  }
}

TEST(ControlRiccati, ZeroOrderHoldIsExactForTheDoubleIntegrator) {
  const double dt = 0.013;
  const ErrorModel model = discrete_error_model(dt);
  StateMatrix a = StateMatrix::Identity();
  a.block<3, 3>(0, 3) = dt * Eigen::Matrix3d::Identity();
  InputMatrix b = InputMatrix::Zero();
  b.block<3, 3>(0, 0) = 0.5 * dt * dt * Eigen::Matrix3d::Identity();
  b.block<3, 3>(3, 0) = dt * Eigen::Matrix3d::Identity();
  b(6, 3) = dt;
  EXPECT_LT((model.a - a).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((model.b - b).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(ControlRiccati, MatrixExponentialOfARotation) {
  Eigen::MatrixXd generator(2, 2);
  generator << 0, -3, 3, 0;  // norm 3: needs scaling and squaring
  const Eigen::MatrixXd rotation = matrix_exponential(generator);
  EXPECT_NEAR(rotation(0, 0), std::cos(3.0), 1e-12);
  EXPECT_NEAR(rotation(1, 0), std::sin(3.0), 1e-12);
}

TEST(ControlRiccati, ReportsUnstabilisableSystems) {
  // An unstable mode the input cannot reach.
  Eigen::MatrixXd a(2, 2), b(2, 1);
  a << 1.05, 0, 0, 0.5;
  b << 0, 1;
  const RiccatiSolution solution = solve_discrete_riccati(a, b, Eigen::MatrixXd::Identity(2, 2),
                                                          Eigen::MatrixXd::Identity(1, 1));
  EXPECT_FALSE(solution.ok);
  EXPECT_FALSE(solution.message.empty());
}

TEST(ControlRiccati, ReportsUndetectableMarginalModes) {
  // Q does not see the integrator, so the optimum leaves it marginally stable: not stabilising.
  const RiccatiSolution solution = solve_discrete_riccati(
      Eigen::MatrixXd::Constant(1, 1, 1), Eigen::MatrixXd::Constant(1, 1, 0.02),
      Eigen::MatrixXd::Zero(1, 1), Eigen::MatrixXd::Constant(1, 1, 1));
  EXPECT_FALSE(solution.ok);
  EXPECT_NE(solution.message.find("not stable"), std::string::npos) << solution.message;
}

TEST(ControlRiccati, RejectsInvalidWeightsAndSizes) {
  const ErrorModel model = discrete_error_model(0.02);
  const Eigen::MatrixXd a = model.a, b = model.b, q = default_state_weights();
  Eigen::MatrixXd r = default_input_weights();
  r(3, 3) = 0;
  EXPECT_NE(solve_discrete_riccati(a, b, q, r).message.find("R must be positive definite"),
            std::string::npos);
  Eigen::MatrixXd negative_q = q;
  negative_q(0, 0) = -1;
  EXPECT_FALSE(solve_discrete_riccati(a, b, negative_q, default_input_weights()).ok);
  EXPECT_FALSE(solve_discrete_riccati(a, b.leftCols(2), q, default_input_weights()).ok);
  Eigen::MatrixXd nan_q = q;
  nan_q(1, 1) = std::nan("");
  EXPECT_FALSE(solve_discrete_riccati(a, b, nan_q, default_input_weights()).ok);
}

TEST(ControlRiccati, AgentRefusesWeightsWithoutAStabilisingGain) {
  AgentParameters parameters;
  parameters.r(0, 0) = -1;
  EXPECT_THROW(ControlAgent("cf1", parameters), std::invalid_argument);
  parameters = AgentParameters{};
  parameters.mass = 0;
  EXPECT_THROW(ControlAgent("cf1", parameters), std::invalid_argument);
}

TEST(ControlRiccati, RegulatorAddsFeedForward) {
  const LqrDesign design = design_lqr(0.01, default_state_weights(), default_input_weights());
  const LqrRegulator regulator(design.gain, 0.7);
  ErrorState error = ErrorState::Zero();
  error(0) = 0.1;
  const ControlInput u = regulator.control(error, Eigen::Vector3d(1, 2, 3));
  EXPECT_NEAR(u(0), -design.gain(0, 0) * 0.1 + 0.7, 1e-12);
  EXPECT_NEAR(u(1), 1.4, 1e-12);
  EXPECT_NEAR(u(2), 2.1, 1e-12);
  EXPECT_NEAR(u(3), 0, 1e-12);
}

}  // namespace
}  // namespace lf::control
