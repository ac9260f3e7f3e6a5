// ErrorQuantiles, the fixed-memory percentiles of lf-sim's tracking errors: nearest-rank
// percentiles within 0.5% of the exact ones, extremes exact, bad samples ignored.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "sim_fleet/error_quantiles.hpp"

namespace lf::sim {
namespace {

double exact_quantile(std::vector<double> samples, double q) {
  std::sort(samples.begin(), samples.end());
  const auto rank = static_cast<std::size_t>(std::ceil(q * static_cast<double>(samples.size())));
  return samples[std::max<std::size_t>(rank, 1) - 1];
}

TEST(ErrorQuantiles, AreZeroWithoutSamplesAndExactForOne) {
  ErrorQuantiles quantiles;
  EXPECT_EQ(quantiles.count(), 0u);
  EXPECT_EQ(quantiles.quantile(0.5), 0.0);
  quantiles.add(0.0123);
  EXPECT_DOUBLE_EQ(quantiles.quantile(0.5), 0.0123);  // kept within [min, max]
  EXPECT_DOUBLE_EQ(quantiles.quantile(0.95), 0.0123);
}

TEST(ErrorQuantiles, AreWithinHalfAPercentOfTheExactOnes) {
  std::mt19937_64 random(11);
  std::lognormal_distribution<double> error(std::log(0.02), 0.8);  // about 2 cm, long tail
  ErrorQuantiles quantiles;
  std::vector<double> samples;
  for (int i = 0; i < 50000; ++i) {
    samples.push_back(error(random));
    quantiles.add(samples.back());
  }
  EXPECT_EQ(quantiles.count(), samples.size());
  for (const double q : {0.01, 0.25, 0.5, 0.9, 0.95, 0.99}) {
    const double exact = exact_quantile(samples, q);
    EXPECT_NEAR(quantiles.quantile(q), exact, 0.005 * exact) << q;
  }
  EXPECT_DOUBLE_EQ(quantiles.quantile(0), *std::min_element(samples.begin(), samples.end()));
  EXPECT_DOUBLE_EQ(quantiles.quantile(1), *std::max_element(samples.begin(), samples.end()));
}

TEST(ErrorQuantiles, NearestRankOnAFewSamples) {
  ErrorQuantiles quantiles;
  for (const double mm : {1.0, 2.0, 3.0, 4.0, 100.0}) quantiles.add(mm / 1000);
  EXPECT_NEAR(quantiles.quantile(0.5), 0.003, 0.003 * 0.005);  // the 3rd of 5
  EXPECT_NEAR(quantiles.quantile(0.8), 0.004, 0.004 * 0.005);  // the 4th
  EXPECT_DOUBLE_EQ(quantiles.quantile(0.95), 0.1);             // the 5th: the max
}

TEST(ErrorQuantiles, IgnoreBadSamplesAndKeepTinyAndHugeOnes) {
  ErrorQuantiles quantiles;
  quantiles.add(std::numeric_limits<double>::quiet_NaN());
  quantiles.add(std::numeric_limits<double>::infinity());
  quantiles.add(-0.1);
  EXPECT_EQ(quantiles.count(), 0u);
  quantiles.add(1e-9);  // below the first bin: counted, reported as the min
  quantiles.add(5e4);   // above the last edge: counted, reported as the max
  EXPECT_EQ(quantiles.count(), 2u);
  EXPECT_DOUBLE_EQ(quantiles.quantile(0.5), 1e-9);
  EXPECT_DOUBLE_EQ(quantiles.quantile(1.0), 5e4);
}

}  // namespace
}  // namespace lf::sim
