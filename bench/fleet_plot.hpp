// The fleet load test's plots: plot.svg (tracking error RMS and max over the run, from lf-sim,
// and the planner's solve time over the run, from the database), the scatter of time waited
// against distance travelled per goal for several runs (sync against async, as in the paper), and
// the tracking error distributions of several runs (one-shot against replanning, as in the
// paper's navigation figure).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "bench/fleet_history.hpp"

namespace lf::bench {

// Points of one series, (x, y), reduced to at most `buckets` points: each bucket of x keeps the
// largest y (so spikes stay visible).
std::vector<std::pair<double, double>> bucket_max(
    const std::vector<std::pair<double, double>>& points, double x_min, double x_max, int buckets);

// `sim_summary` is lf-sim's summary (tracking.series), shifted by `sim_offset_s` (the time lf-sim
// ran before the window); plans' times are relative to `window_start_ms`.
std::string fleet_plot_svg(const nlohmann::json& sim_summary, double sim_offset_s,
                           const std::vector<PlanTiming>& plans, long long window_start_ms,
                           double measured_s, double rate_hz, const std::string& title);

struct ScatterSeries {
  std::string name;
  std::vector<std::pair<double, double>> points;  // (distance m, waited s)
};
std::string wait_distance_scatter_svg(const std::vector<ScatterSeries>& series,
                                      const std::string& title);

struct DistributionSeries {
  std::string name;
  std::vector<std::pair<double, double>> quantiles;  // (share, error m), share ascending
  double max_m = 0;                                  // the largest error, marked past the curve
};
// A report's tracking.quantiles_m and max_m; no quantiles for reports from before lf-sim gave them.
DistributionSeries tracking_distribution(const std::string& name, const nlohmann::json& report);
// The distributions as cumulative curves (error on x, share of samples at or below it on y), each
// run's max a mark at share 1.
std::string tracking_distribution_svg(const std::vector<DistributionSeries>& series,
                                      const std::string& title);

}  // namespace lf::bench
