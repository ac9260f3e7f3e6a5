#include "sim_fleet/wind.hpp"

#include <cmath>

namespace lf::sim {

WindGust::WindGust(const WindParams& params, std::uint64_t seed)
    : params_(params),
      deviation_(params.gust_std, params.gust_std, params.vertical_gust_std),
      rng_(seed) {
  gust_ = deviation_.cwiseProduct(standard_normal3());
}

Eigen::Vector3d WindGust::standard_normal3() {
  // Three draws in a fixed order: the evaluation order of constructor arguments is unspecified.
  const double x = normal_(rng_);
  const double y = normal_(rng_);
  const double z = normal_(rng_);
  return {x, y, z};
}

void WindGust::advance(double dt) {
  if (deviation_.isZero()) return;
  // The exact transition of the process over dt: valid for any dt, no Euler bias.
  const double decay = std::exp(-dt / params_.correlation_time);
  const double spread = std::sqrt(1.0 - decay * decay);
  gust_ = decay * gust_ + spread * deviation_.cwiseProduct(standard_normal3());
}

}  // namespace lf::sim
