// Percentiles of a long stream of non-negative errors (metres) in fixed memory: a histogram of
// logarithmic bins 1% wide from 1 um to 10 km, so a percentile is within 0.5% of the exact one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace lf::sim {

class ErrorQuantiles {
 public:
  ErrorQuantiles();

  // Non-finite and negative values are ignored.
  void add(double value);
  std::uint64_t count() const { return count_; }
  // The nearest-rank q-quantile (q in [0, 1]: the smallest sample with at least q n samples at or
  // below it), as its bin's geometric centre kept within [min, max] of the samples; 0 without any.
  double quantile(double q) const;

 private:
  std::vector<std::uint64_t> bins_;  // [0]: below the first edge, [last]: from the last edge up
  std::uint64_t count_ = 0;
  double min_ = std::numeric_limits<double>::infinity();
  double max_ = 0;
};

}  // namespace lf::sim
