// The fleet load test's plots: plot.svg (tracking error RMS and max over the run, from lf-sim,
// and the planner's solve time over the run, from the database) and the scatter of time waited
// against distance travelled per goal for several runs (sync against async, as in the paper).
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

}  // namespace lf::bench
