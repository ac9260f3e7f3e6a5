#include "sim_fleet/error_quantiles.hpp"

#include <algorithm>
#include <cmath>

namespace lf::sim {
namespace {

constexpr double kFirstEdge = 1e-6;  // m
constexpr double kLastEdge = 1e4;    // m
constexpr double kBinRatio = 1.01;

std::size_t bin_count() {
  return 2 + static_cast<std::size_t>(
                 std::ceil(std::log(kLastEdge / kFirstEdge) / std::log(kBinRatio)));
}

}  // namespace

ErrorQuantiles::ErrorQuantiles() : bins_(bin_count(), 0) {}

void ErrorQuantiles::add(double value) {
  if (!std::isfinite(value) || value < 0) return;
  std::size_t bin = 0;
  if (value >= kFirstEdge) {
    const double index = std::floor(std::log(value / kFirstEdge) / std::log(kBinRatio));
    bin = std::min(bins_.size() - 1, 1 + static_cast<std::size_t>(index));
  }
  ++bins_[bin];
  ++count_;
  min_ = std::min(min_, value);
  max_ = std::max(max_, value);
}

double ErrorQuantiles::quantile(double q) const {
  if (count_ == 0) return 0;
  const double rank = std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_));
  const std::uint64_t wanted = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(rank));
  std::uint64_t seen = 0;
  std::size_t bin = 0;
  for (; bin + 1 < bins_.size(); ++bin) {
    seen += bins_[bin];
    if (seen >= wanted) break;
  }
  if (bin == 0) return min_;
  if (bin + 1 == bins_.size()) return max_;  // the open bin above the last edge
  // Bin k >= 1 holds [first edge * ratio^(k-1), first edge * ratio^k).
  const double centre = kFirstEdge * std::pow(kBinRatio, static_cast<double>(bin) - 0.5);
  return std::clamp(centre, min_, max_);
}

}  // namespace lf::sim
