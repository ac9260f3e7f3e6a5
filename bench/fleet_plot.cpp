// The fleet load test's plots: plot.svg (tracking error RMS and max over the run, from lf-sim,
// and the planner's solve time over the run, from the database) and the scatter of time waited
// against distance travelled per goal for several runs (sync against async, as in the paper).
#include "bench/fleet_plot.hpp"

#include <algorithm>
#include <cmath>

#include "bench/markdown_table.hpp"
#include "bench/svg_chart.hpp"

namespace lf::bench {
namespace {

using nlohmann::json;

constexpr double kWidth = 900;
constexpr double kLeft = 80;
constexpr double kPanelWidth = 780;
constexpr double kPanelHeight = 220;
constexpr int kBuckets = 600;
const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd"};

ChartPoints series_points(const json& t, const json& values, double offset_s, double scale) {
  ChartPoints points;
  if (!t.is_array() || !values.is_array()) return points;
  for (std::size_t i = 0; i < std::min(t.size(), values.size()); ++i)
    if (t[i].is_number() && values[i].is_number())
      points.push_back({t[i].get<double>() - offset_s, values[i].get<double>() * scale});
  return points;
}

double max_y(const ChartPoints& points, double floor) {
  double y = floor;
  for (const auto& p : points) y = std::max(y, p.second);
  return y;
}

// A small diamond around (x, y) in data units, `size` pixels across.
ChartPoints diamond(const ChartArea& area, double x, double y, double size) {
  const double dx = size / 2 * (area.x.max - area.x.min) / area.width;
  const double dy = size / 2 * (area.y.max - area.y.min) / area.height;
  return {{x - dx, y}, {x, y + dy}, {x + dx, y}, {x, y - dy}, {x - dx, y}};
}

}  // namespace

std::vector<std::pair<double, double>> bucket_max(
    const std::vector<std::pair<double, double>>& points, double x_min, double x_max, int buckets) {
  if (points.size() <= static_cast<std::size_t>(buckets) || x_max <= x_min) return points;
  const double width = (x_max - x_min) / buckets;
  std::vector<std::pair<double, double>> kept;
  for (const auto& point : points) {
    const double bucket_x = x_min + width * (std::floor((point.first - x_min) / width) + 0.5);
    if (!kept.empty() && kept.back().first == bucket_x)
      kept.back().second = std::max(kept.back().second, point.second);
    else
      kept.push_back({bucket_x, point.second});
  }
  return kept;
}

std::string fleet_plot_svg(const json& sim_summary, double sim_offset_s,
                           const std::vector<PlanTiming>& plans, long long window_start_ms,
                           double measured_s, double rate_hz, const std::string& title) {
  const double end_s = std::max(measured_s, 1.0);
  const json series = sim_summary.is_object()
                          ? sim_summary.value("tracking", json::object()).value("series", json())
                          : json();
  ChartPoints rms, max;
  if (series.is_object()) {
    rms = bucket_max(series_points(series["t_s"], series["rms_m"], sim_offset_s, 100), 0, end_s,
                     kBuckets);
    max = bucket_max(series_points(series["t_s"], series["max_m"], sim_offset_s, 100), 0, end_s,
                     kBuckets);
  }
  std::erase_if(rms, [&](const auto& p) { return p.first < 0 || p.first > end_s; });
  std::erase_if(max, [&](const auto& p) { return p.first < 0 || p.first > end_s; });
  ChartPoints solve;
  for (const PlanTiming& plan : plans)
    solve.push_back({static_cast<double>(plan.time_ms - window_start_ms) / 1000.0, plan.solve_ms});
  solve = bucket_max(solve, 0, end_s, kBuckets);

  SvgChartDocument svg(kWidth, 720, title,
                       "tracking error from lf-sim (true position against the plan's reference, "
                       "max per bucket); replan time from the server's database");
  const AxisRange x = nice_axis(0, end_s, 10);
  const ChartArea tracking{kLeft, 90, kPanelWidth, kPanelHeight, x, nice_axis(0, max_y(max, 1), 5)};
  svg.axes(tracking, "tracking error", "time since the first goals (s)", "cm");
  svg.polyline(tracking, max, {kColors[1], 1.2, "", 1});
  svg.polyline(tracking, rms, {kColors[0], 1.5, "", 1});
  svg.legend(tracking, {{"max over robots", {kColors[1], 1.2, "", 1}},
                        {"RMS over robots", {kColors[0], 1.5, "", 1}}});
  const double period_ms = 1000.0 / rate_hz;
  const ChartArea planner{kLeft,       400,
                          kPanelWidth, kPanelHeight,
                          x,           nice_axis(0, std::max(max_y(solve, 1), period_ms * 1.1), 5)};
  svg.axes(planner, "planner solve time per replan", "time since the first goals (s)", "ms");
  svg.polyline(planner, solve, {kColors[2], 1.2, "", 1});
  svg.horizontal_line(planner, period_ms, {"#555555", 1, "4 3"},
                      std::string("period ").append(shortest_number(period_ms)).append(" ms"));
  svg.legend(planner, {{"solve time (max per bucket)", {kColors[2], 1.2, "", 1}}});
  return svg.finish();
}

std::string wait_distance_scatter_svg(const std::vector<ScatterSeries>& series,
                                      const std::string& title) {
  double max_distance = 1, max_wait = 1;
  for (const ScatterSeries& s : series)
    for (const auto& [distance, waited] : s.points) {
      max_distance = std::max(max_distance, distance);
      max_wait = std::max(max_wait, waited);
    }
  SvgChartDocument svg(
      kWidth, 560, title,
      "one mark per reached goal (lf-missiond): the robot's idle wait before the goal "
      "against the straight-line distance to it");
  const ChartArea area{
      kLeft, 90, kPanelWidth, 380, nice_axis(0, max_distance, 8), nice_axis(0, max_wait, 6)};
  svg.axes(area, "time waited against distance travelled", "distance to the goal (m)",
           "waited (s)");
  std::vector<ChartLegendEntry> legend;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const Stroke stroke{kColors[i % 5], 1.2, "", 0.8};
    for (const auto& [distance, waited] : series[i].points)
      svg.polyline(area, diamond(area, distance, waited, 6), stroke);
    legend.push_back(
        {series[i].name + " (" + std::to_string(series[i].points.size()) + " goals)", stroke});
  }
  svg.legend(area, legend);
  return svg.finish();
}

DistributionSeries tracking_distribution(const std::string& name, const nlohmann::json& report) {
  DistributionSeries series{name, {}, 0};
  const nlohmann::json tracking = report.value("tracking", nlohmann::json::object());
  for (const nlohmann::json& pair : tracking.value("quantiles_m", nlohmann::json::array()))
    if (pair.is_array() && pair.size() == 2 && pair[1].is_number())
      series.quantiles.emplace_back(pair[0].get<double>(), pair[1].get<double>());
  const nlohmann::json max = tracking.value("max_m", nlohmann::json());
  if (max.is_number()) series.max_m = max.get<double>();
  return series;
}

std::string tracking_distribution_svg(const std::vector<DistributionSeries>& series,
                                      const std::string& title) {
  double max_cm = 1;
  for (const DistributionSeries& s : series) max_cm = std::max(max_cm, 100 * s.max_m);
  SvgChartDocument svg(kWidth, 560, title,
                       "tracking error from lf-sim (true position against the plan's reference, "
                       "every robot and sample): the share of samples at or below each error; "
                       "a diamond marks each run's max");
  const ChartArea area{kLeft, 90, kPanelWidth, 380, nice_axis(0, max_cm, 8), nice_axis(0, 1, 5)};
  svg.axes(area, "tracking error distribution", "tracking error (cm)", "share of samples");
  std::vector<ChartLegendEntry> legend;
  for (std::size_t i = 0; i < series.size(); ++i) {
    const DistributionSeries& s = series[i];
    if (s.quantiles.empty()) continue;
    const Stroke stroke{kColors[i % 5], 1.8, i >= 5 ? "5 3" : "", 1};
    ChartPoints curve{{0, 0}};
    for (const auto& [share, error] : s.quantiles) curve.emplace_back(100 * error, share);
    curve.emplace_back(100 * s.max_m, 1);
    svg.polyline(area, curve, stroke);
    svg.polyline(area, diamond(area, 100 * s.max_m, 1, 6), stroke);
    const auto p95 = std::find_if(s.quantiles.begin(), s.quantiles.end(),
                                  [](const auto& q) { return q.first >= 0.95 - 1e-9; });
    std::string label = s.name;
    if (p95 != s.quantiles.end())
      label.append(" (p95 ").append(fixed_decimals(100 * p95->second, 1)).append(" cm)");
    legend.push_back({label, stroke});
  }
  svg.legend(area, legend);
  return svg.finish();
}

}  // namespace lf::bench
