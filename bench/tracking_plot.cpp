#include "bench/tracking_plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <variant>

#include "bench/markdown_table.hpp"
#include "bench/svg_chart.hpp"
#include "bench/tracking_report.hpp"

namespace lf::bench {
namespace {

constexpr double kWidth = 1000;
constexpr double kHeader = 80;
constexpr double kPathPanel = 380;
constexpr double kPathRow = 500;
constexpr double kErrorHeight = 220;
constexpr double kErrorRow = 330;
constexpr double kColumnX[2] = {90, 580};
const char* const kObstacleColor = "#888888";

constexpr std::array<const char*, 16> kPalette = {
    "#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f",
    "#bcbd22", "#17becf", "#393b79", "#637939", "#8c6d31", "#843c39", "#7b4173", "#3182bd"};

std::string color_of(std::size_t i) {
  return kPalette[i % kPalette.size()];
}

ChartPoints circle(double cx, double cy, double radius) {
  ChartPoints points;
  for (int k = 0; k <= 48; ++k) {
    const double angle = 2 * std::numbers::pi * k / 48;
    points.push_back({cx + radius * std::cos(angle), cy + radius * std::sin(angle)});
  }
  return points;
}

void draw_obstacles(SvgChartDocument& svg, const ChartArea& area,
                    const planner::Instance& instance) {
  const Stroke stroke{kObstacleColor, 1.5, "", 1};
  for (const planner::Obstacle& obstacle : instance.obstacles) {
    if (const auto* cylinder = std::get_if<planner::CylinderObstacle>(&obstacle)) {
      svg.polyline(area, circle(cylinder->center.x(), cylinder->center.y(), cylinder->radius),
                   stroke);
    } else if (const auto* sphere = std::get_if<planner::SphereObstacle>(&obstacle)) {
      svg.polyline(area, circle(sphere->center.x(), sphere->center.y(), sphere->radius), stroke);
    } else if (const auto* box = std::get_if<planner::BoxObstacle>(&obstacle)) {
      svg.polyline(area,
                   {{box->min.x(), box->min.y()},
                    {box->max.x(), box->min.y()},
                    {box->max.x(), box->max.y()},
                    {box->min.x(), box->max.y()},
                    {box->min.x(), box->min.y()}},
                   stroke);
    }
  }
}

ChartPoints xy_of(const planner::Path& path) {
  ChartPoints points;
  for (const planner::Vec3& p : path) points.push_back({p.x(), p.y()});
  return points;
}

ChartPoints xy_of(const nlohmann::json& path) {
  ChartPoints points;
  for (const nlohmann::json& p : path) points.push_back({p[0].get<double>(), p[1].get<double>()});
  return points;
}

void draw_paths(SvgChartDocument& svg, const TrackingCase& run, double left, double top) {
  const planner::Workspace& w = run.instance.workspace;
  const ChartArea area{left,
                       top,
                       kPathPanel,
                       kPathPanel,
                       nice_axis(w.min.x(), w.max.x(), 6),
                       nice_axis(w.min.y(), w.max.y(), 6)};
  svg.axes(area,
           run.files.name + ": " + std::to_string(run.robots) +
               (run.kind == "ground" ? " ground robots" : " multirotors") + ", xy",
           "x (m)", "y (m)");
  draw_obstacles(svg, area, run.instance);
  for (std::size_t i = 0; i < run.solution.paths.size(); ++i) {
    svg.polyline(area, xy_of(run.solution.paths[i]), {color_of(i), 1.2, "4 3", 0.9});
  }
  const nlohmann::json& flown = run.recording["paths"];
  for (std::size_t i = 0; i < flown.size(); ++i) {
    svg.polyline(area, xy_of(flown[i]["path"]), {color_of(i), 1.6, "", 0.8});
  }
  svg.legend(area, {{"planned", {"black", 1.2, "4 3"}},
                    {"flown (ground truth)", {"black", 1.6, ""}},
                    {"obstacle", {kObstacleColor, 1.5, ""}}});
}

ChartPoints series_of(const nlohmann::json& series, const char* field) {
  ChartPoints points;
  const nlohmann::json& t = series["t_s"];
  const nlohmann::json& values = series[field];
  for (std::size_t k = 0; k < t.size() && k < values.size(); ++k) {
    points.push_back({t[k].get<double>(), 100 * values[k].get<double>()});
  }
  return points;
}

void draw_errors(SvgChartDocument& svg, const std::vector<TrackingCase>& runs, double top) {
  double t_max = 1, e_max = 1;
  for (const TrackingCase& run : runs) {
    for (const auto& [t, e] : series_of(run.summary["tracking"]["series"], "max_m")) {
      t_max = std::max(t_max, t);
      e_max = std::max(e_max, e);
    }
  }
  const ChartArea area{kColumnX[0],
                       top,
                       kWidth - kColumnX[0] - 60,
                       kErrorHeight,
                       nice_axis(0, t_max, 8),
                       nice_axis(0, e_max * 1.05, 5)};
  svg.axes(area,
           "Tracking error |p_true - p_plan| over time: RMS over robots (solid), max (dashed)",
           "simulated time (s)", "error (cm)");
  std::vector<ChartLegendEntry> legend;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const nlohmann::json& series = runs[i].summary["tracking"]["series"];
    const std::string color = color_of(i * 3);
    svg.polyline(area, series_of(series, "rms_m"), {color, 1.6, ""});
    svg.polyline(area, series_of(series, "max_m"), {color, 1.0, "4 3"});
    legend.push_back({runs[i].files.name, {color, 1.6, ""}});
  }
  svg.horizontal_line(area, 100 * kTargetMax, {"#d62728", 1.2, "6 3"}, "5 cm (max target)");
  svg.legend(area, legend);
}

}  // namespace

std::string tracking_plot_svg(const std::vector<TrackingCase>& runs, const std::string& title,
                              const std::string& caption) {
  const std::size_t path_rows = (runs.size() + 1) / 2;
  const double height = kHeader + path_rows * kPathRow + kErrorRow;
  SvgChartDocument svg(kWidth, height, title, caption);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    draw_paths(svg, runs[i], kColumnX[i % 2], kHeader + 40 + (i / 2) * kPathRow);
  }
  draw_errors(svg, runs, kHeader + 40 + path_rows * kPathRow);
  return svg.finish();
}

}  // namespace lf::bench
