// Wind as a mean plus Ornstein-Uhlenbeck gusts: dw = -w / tau dt + sigma sqrt(2 / tau) dW, whose
// stationary standard deviation is sigma per axis and whose autocorrelation is exp(-|t| / tau).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <random>

namespace lf::sim {

struct WindParams {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();  // m/s, steady wind
  double gust_std = 0.0;                           // m/s, each horizontal axis (0: no gusts)
  double vertical_gust_std = 0.0;                  // m/s
  double correlation_time = 2.0;                   // s
  // One gust for every robot (a uniform field) instead of one independent gust per robot.
  bool shared_field = false;
};

class WindGust {
 public:
  // Starts in the stationary distribution, so there is no calm start-up transient.
  WindGust(const WindParams& params, std::uint64_t seed);

  void advance(double dt);
  // The air velocity now, mean included (m/s).
  Eigen::Vector3d velocity() const { return params_.mean + gust_; }

 private:
  Eigen::Vector3d standard_normal3();

  WindParams params_;
  Eigen::Vector3d deviation_;  // stationary standard deviation per axis
  Eigen::Vector3d gust_ = Eigen::Vector3d::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
};

}  // namespace lf::sim
