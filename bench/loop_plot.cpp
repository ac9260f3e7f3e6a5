#include "bench/loop_plot.hpp"

#include <algorithm>
#include <sstream>

#include "bench/markdown_table.hpp"
#include "bench/svg_chart.hpp"

namespace lf::bench {
namespace {

constexpr double kWidth = 1000;
constexpr double kHeader = 75;
constexpr double kRowHeight = 370;
constexpr double kPanelHeight = 215;
constexpr double kPanelWidth = 380;
constexpr double kLeftX = 90, kRightX = 590;
const char* const kDeadlineColor = "#d62728";

std::string mode_color(LoopMode mode) {
  switch (mode) {
    case LoopMode::full:
      return "#1f77b4";
    case LoopMode::no_reuse:
      return "#ff7f0e";
    case LoopMode::no_refine:
      return "#9467bd";
  }
  return "black";
}

// Runs of one (n, rate), drawn with full mode last so that it is on top.
struct ConfigRuns {
  int robots;
  double rate_hz;
  std::vector<const LoopRun*> runs;
};

std::vector<ConfigRuns> group_by_config(const std::vector<LoopRun>& runs) {
  std::vector<ConfigRuns> groups;
  for (const LoopRun& run : runs) {
    if (run.cycles.empty()) continue;
    auto group = std::find_if(groups.begin(), groups.end(), [&](const ConfigRuns& g) {
      return g.robots == run.config.robots && g.rate_hz == run.config.rate_hz;
    });
    if (group == groups.end())
      group = groups.insert(groups.end(), {run.config.robots, run.config.rate_hz, {}});
    group->runs.push_back(&run);
  }
  for (ConfigRuns& group : groups)
    std::stable_sort(group.runs.begin(), group.runs.end(), [](const LoopRun* a, const LoopRun* b) {
      return static_cast<int>(a->config.mode) > static_cast<int>(b->config.mode);
    });
  return groups;
}

std::vector<ChartLegendEntry> mode_legend(const ConfigRuns& group) {
  std::vector<ChartLegendEntry> legend;
  for (auto run = group.runs.rbegin(); run != group.runs.rend(); ++run)
    legend.push_back({mode_name((*run)->config.mode), {mode_color((*run)->config.mode), 2, ""}});
  return legend;
}

void draw_replan_times(SvgChartDocument& svg, const ConfigRuns& group, double top) {
  const LoopConfig& config = group.runs.front()->config;
  const double period = config.period_ms();
  const double miss_line = period + config.deadline_slack_ms;
  double slowest = 0;
  int cycles = 0;
  for (const LoopRun* run : group.runs) {
    cycles = std::max(cycles, static_cast<int>(run->cycles.size()));
    for (const CycleSample& c : run->cycles) slowest = std::max(slowest, c.replan_ms);
  }
  // Up to three periods: one slow outlier must not flatten the rest; clipped cycles are counted.
  const double y_max = std::clamp(slowest * 1.05, 1.25 * miss_line, 3 * period);
  const ChartArea area{
      kLeftX, top, kPanelWidth, kPanelHeight, nice_axis(0, cycles, 5), nice_axis(0, y_max, 5)};
  svg.axes(area, "Replan time per cycle", "cycle", "replan() wall time (ms)");
  int clipped = 0;
  for (const LoopRun* run : group.runs) {
    ChartPoints points;
    for (std::size_t i = 0; i < run->cycles.size(); ++i) {
      points.push_back({static_cast<double>(i), run->cycles[i].replan_ms});
      clipped += run->cycles[i].replan_ms > area.y.max;
    }
    svg.polyline(area, points, {mode_color(run->config.mode), 1, "", 0.8});
  }
  svg.horizontal_line(area, period, {kDeadlineColor, 1.2, "2 3"},
                      "deadline " + shortest_number(period) + " ms", true);
  svg.horizontal_line(area, miss_line, {kDeadlineColor, 1.2, "6 3"},
                      "miss above " + shortest_number(miss_line) + " ms");
  if (clipped > 0)
    svg.text(area.left + 6, area.top + 14,
             std::to_string(clipped) + " cycles above the axis (drawn at its top)", 11, "start",
             std::string("fill=\"") + kDeadlineColor + "\"");
  std::vector<ChartLegendEntry> legend = mode_legend(group);
  legend.push_back({"deadline / miss", {kDeadlineColor, 1.2, "6 3"}});
  svg.legend(area, legend);
}

void draw_goals(SvgChartDocument& svg, const ConfigRuns& group, double top) {
  const double period_s = group.runs.front()->config.period_s();
  double duration = 0;
  int most = 0;
  for (const LoopRun* run : group.runs) {
    duration = std::max(duration, run->cycles.size() * period_s);
    most = std::max(most, run->cycles.back().goals_reached);
  }
  const ChartArea area{kRightX,
                       top,
                       kPanelWidth,
                       kPanelHeight,
                       nice_axis(0, duration, 5),
                       nice_axis(0, std::max(most, 1), 5)};
  svg.axes(area, "Goals reached", "simulated time (s)", "goals reached (cumulative)");
  for (const LoopRun* run : group.runs) {
    ChartPoints points{{0, 0}};
    for (std::size_t i = 0; i < run->cycles.size(); ++i)
      points.push_back({(i + 1) * period_s, static_cast<double>(run->cycles[i].goals_reached)});
    svg.polyline(area, points, {mode_color(run->config.mode), 1.8, ""});
  }
  svg.legend(area, mode_legend(group));
}

void draw_row_heading(SvgChartDocument& svg, const ConfigRuns& group, double top) {
  const LoopConfig& config = group.runs.front()->config;
  svg.text(kWidth / 2, top - 38,
           "n = " + std::to_string(group.robots) + " robots at " + shortest_number(group.rate_hz) +
               " Hz (deadline " + shortest_number(config.period_ms()) + " ms), " +
               std::to_string(config.pedestrians) + " pedestrians",
           14, "middle", "font-weight=\"bold\"");
}

}  // namespace

std::string loop_plot_svg(const std::vector<LoopRun>& runs, const std::string& title,
                          const std::string& caption) {
  const std::vector<ConfigRuns> groups = group_by_config(runs);
  const double height = kHeader + std::max<std::size_t>(groups.size(), 1) * kRowHeight;
  SvgChartDocument svg(kWidth, height, title, caption);
  for (std::size_t row = 0; row < groups.size(); ++row) {
    const double top = kHeader + 65 + row * kRowHeight;
    draw_row_heading(svg, groups[row], top);
    draw_replan_times(svg, groups[row], top);
    draw_goals(svg, groups[row], top);
  }
  if (groups.empty()) svg.text(kWidth / 2, kHeader + 60, "no cycles ran", 14, "middle");
  return svg.finish();
}

}  // namespace lf::bench
