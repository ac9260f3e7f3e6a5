#include "bench/bench_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iterator>
#include <optional>
#include <sstream>
#include <utility>

#include "planner/io/svg.hpp"

namespace lf::bench {
namespace {

constexpr double kWidth = 1000;
constexpr double kHeight = 510;
constexpr double kPanelWidth = 380;
constexpr double kPanelHeight = 290;
constexpr double kPanelTop = 110;
constexpr double kLeftPanelX = 90;
constexpr double kRightPanelX = 590;
constexpr double kAnytimeWidth = 900;
constexpr double kAnytimePanelWidth = 640;
constexpr double kAnytimePanelX = (kAnytimeWidth - kAnytimePanelWidth) / 2 + 20;  // y label left

const char* const kSuccessColor = "#1f77b4";
const char* const kMedianColor = "#1f77b4";
const char* const kP95Color = "#ff7f0e";
const char* const kTargetColor = "#2ca02c";
const char* const kLimitColor = "#d62728";
// One per n in the anytime plot; no green or red, which mark targets and limits.
const char* const kLineColors[] = {"#1f77b4", "#ff7f0e", "#9467bd", "#8c564b",
                                   "#e377c2", "#17becf", "#7f7f7f"};

std::string number(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", value);
  return buffer;
}

// Tick labels: shortest form, so 20 prints as "20" and 2.5 as "2.5".
std::string tick_label(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", value);
  return buffer;
}

// 1, 2 or 5 times a power of ten, giving about `ticks` intervals over `range`.
double nice_step(double range, int ticks) {
  const double raw = range / ticks;
  const double magnitude = std::pow(10, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  const double nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return nice * magnitude;
}

// An x-axis tick: where it goes and what it says.
struct Tick {
  double value;
  std::string label;
};

// A plot area in SVG pixels and the data ranges it shows.
struct Panel {
  double left, top, width, height;
  double x_min, x_max, y_min, y_max, y_step;
  std::vector<Tick> x_ticks;

  double x(double value) const { return left + width * (value - x_min) / (x_max - x_min); }
  double y(double value) const { return top + height * (1 - (value - y_min) / (y_max - y_min)); }
};

struct Series {
  const char* color;
  bool dashed;
  bool square_markers;
  std::vector<std::pair<double, std::optional<double>>> points;  // (x, value or missing)
};

void draw_text(std::ostringstream& svg, double x, double y, const std::string& text,
               const char* anchor = "middle", int size = 13, const char* extra = "") {
  svg << "<text x=\"" << number(x) << "\" y=\"" << number(y) << "\" font-size=\"" << size
      << "\" text-anchor=\"" << anchor << "\" " << extra << ">" << planner::escape_xml(text)
      << "</text>\n";
}

void draw_axes(std::ostringstream& svg, const Panel& panel, const std::string& x_label,
               const std::string& y_label, const std::string& title) {
  const double bottom = panel.top + panel.height;
  const int y_steps = static_cast<int>(std::lround((panel.y_max - panel.y_min) / panel.y_step));
  for (int step = 0; step <= y_steps; ++step) {
    const double value = panel.y_min + step * panel.y_step;
    const double y = panel.y(value);
    svg << "<line x1=\"" << number(panel.left) << "\" y1=\"" << number(y) << "\" x2=\""
        << number(panel.left + panel.width) << "\" y2=\"" << number(y)
        << "\" stroke=\"#e0e0e0\"/>\n";
    svg << "<line x1=\"" << number(panel.left - 5) << "\" y1=\"" << number(y) << "\" x2=\""
        << number(panel.left) << "\" y2=\"" << number(y) << "\" stroke=\"black\"/>\n";
    draw_text(svg, panel.left - 8, y + 4, tick_label(value), "end", 12);
  }
  for (const Tick& tick : panel.x_ticks) {
    const double x = panel.x(tick.value);
    svg << "<line x1=\"" << number(x) << "\" y1=\"" << number(bottom) << "\" x2=\"" << number(x)
        << "\" y2=\"" << number(bottom + 5) << "\" stroke=\"black\"/>\n";
    draw_text(svg, x, bottom + 19, tick.label, "middle", 12);
  }
  svg << "<rect x=\"" << number(panel.left) << "\" y=\"" << number(panel.top) << "\" width=\""
      << number(panel.width) << "\" height=\"" << number(panel.height)
      << "\" fill=\"none\" stroke=\"black\"/>\n";
  draw_text(svg, panel.left + panel.width / 2, bottom + 42, x_label);
  const double y_label_x = panel.left - 52;
  const double y_label_y = panel.top + panel.height / 2;
  draw_text(
      svg, y_label_x, y_label_y, y_label, "middle", 13,
      ("transform=\"rotate(-90 " + number(y_label_x) + " " + number(y_label_y) + ")\"").c_str());
  draw_text(svg, panel.left + panel.width / 2, panel.top - 12, title, "middle", 14,
            "font-weight=\"bold\"");
}

void draw_marker(std::ostringstream& svg, double x, double y, const char* color, bool square) {
  if (square)
    svg << "<rect x=\"" << number(x - 4) << "\" y=\"" << number(y - 4)
        << "\" width=\"8\" height=\"8\" fill=\"" << color << "\"/>\n";
  else
    svg << "<circle cx=\"" << number(x) << "\" cy=\"" << number(y) << "\" r=\"4.5\" fill=\""
        << color << "\"/>\n";
}

void draw_diamond(std::ostringstream& svg, double x, double y, const char* color) {
  svg << "<polygon points=\"" << number(x) << "," << number(y - 7) << " " << number(x + 7) << ","
      << number(y) << " " << number(x) << "," << number(y + 7) << " " << number(x - 7) << ","
      << number(y) << "\" fill=\"none\" stroke=\"" << color << "\" stroke-width=\"2\"/>\n";
}

// Connects consecutive points that both have values; a missing value breaks the line.
void draw_series(std::ostringstream& svg, const Panel& panel, const Series& series) {
  const char* dash = series.dashed ? " stroke-dasharray=\"6 4\"" : "";
  for (std::size_t i = 1; i < series.points.size(); ++i) {
    const auto& [x0, v0] = series.points[i - 1];
    const auto& [x1, v1] = series.points[i];
    if (!v0 || !v1) continue;
    svg << "<line x1=\"" << number(panel.x(x0)) << "\" y1=\"" << number(panel.y(*v0)) << "\" x2=\""
        << number(panel.x(x1)) << "\" y2=\"" << number(panel.y(*v1)) << "\" stroke=\""
        << series.color << "\" stroke-width=\"2\"" << dash << "/>\n";
  }
  for (const auto& [x, value] : series.points)
    if (value) draw_marker(svg, panel.x(x), panel.y(*value), series.color, series.square_markers);
}

// A target off the scale would be drawn outside the panel.
bool on_scale(const Panel& panel, const PlotTarget& target) {
  return target.x >= panel.x_min && target.x <= panel.x_max && target.value >= panel.y_min &&
         target.value <= panel.y_max;
}

void draw_targets(std::ostringstream& svg, const Panel& panel,
                  const std::vector<PlotTarget>& targets) {
  for (const PlotTarget& target : targets)
    if (on_scale(panel, target))
      draw_diamond(svg, panel.x(target.x), panel.y(target.value), kTargetColor);
}

// The limit as a dotted line, or, when the data sit far below it, as a note: scaling the axis to
// the limit would flatten the curves that the targets are about.
void draw_limit(std::ostringstream& svg, const Panel& panel, double limit_ms) {
  const std::string color = std::string("fill=\"") + kLimitColor + "\"";
  const std::string label = tick_label(limit_ms) + " ms limit";
  if (limit_ms > panel.y_max) {
    draw_text(svg, panel.left + panel.width - 6, panel.top + 16, label + " (above this range)",
              "end", 11, color.c_str());
    return;
  }
  const double y = panel.y(limit_ms);
  svg << "<line x1=\"" << number(panel.left) << "\" y1=\"" << number(y) << "\" x2=\""
      << number(panel.left + panel.width) << "\" y2=\"" << number(y) << "\" stroke=\""
      << kLimitColor << "\" stroke-width=\"1.5\" stroke-dasharray=\"2 3\"/>\n";
  draw_text(svg, panel.left + panel.width - 6, y - 5, label, "end", 11, color.c_str());
}

enum class LegendGlyph { circle_line, square_dashed_line, diamond, dotted_line };

struct LegendEntry {
  std::string label;
  const char* color;
  LegendGlyph glyph;
};

// Rough width of a 12 px sans-serif label; only used to space legend entries.
double label_width(const std::string& label) {
  return 6.8 * static_cast<double>(label.size());
}

void draw_legend_glyph(std::ostringstream& svg, double x0, double x1, double y,
                       const LegendEntry& entry) {
  const char* dash = entry.glyph == LegendGlyph::square_dashed_line ? " stroke-dasharray=\"6 4\""
                     : entry.glyph == LegendGlyph::dotted_line      ? " stroke-dasharray=\"2 3\""
                                                                    : "";
  if (entry.glyph != LegendGlyph::diamond)
    svg << "<line x1=\"" << number(x0) << "\" y1=\"" << number(y) << "\" x2=\"" << number(x1)
        << "\" y2=\"" << number(y) << "\" stroke=\"" << entry.color << "\" stroke-width=\"2\""
        << dash << "/>\n";
  const double middle = (x0 + x1) / 2;
  if (entry.glyph == LegendGlyph::circle_line) draw_marker(svg, middle, y, entry.color, false);
  if (entry.glyph == LegendGlyph::square_dashed_line)
    draw_marker(svg, middle, y, entry.color, true);
  if (entry.glyph == LegendGlyph::diamond) draw_diamond(svg, middle, y, entry.color);
}

// One row centred under the panel: outside the plot area, so it can never hide data.
void draw_legend(std::ostringstream& svg, const Panel& panel,
                 const std::vector<LegendEntry>& entries) {
  constexpr double kGlyph = 28, kGap = 6, kSpacing = 18;
  double total = 0;
  for (const LegendEntry& entry : entries)
    total += kGlyph + kGap + label_width(entry.label) + kSpacing;
  total -= kSpacing;
  double x = panel.left + (panel.width - total) / 2;
  const double y = panel.top + panel.height + 70;
  for (const LegendEntry& entry : entries) {
    draw_legend_glyph(svg, x, x + kGlyph, y, entry);
    draw_text(svg, x + kGlyph + kGap, y + 4, entry.label, "start", 12);
    x += kGlyph + kGap + label_width(entry.label) + kSpacing;
  }
}

void draw_no_data_note(std::ostringstream& svg, const Panel& panel) {
  draw_text(svg, panel.left + panel.width / 2, panel.top + panel.height / 2, "no solved instances",
            "middle", 14, "fill=\"#888\"");
}

std::vector<Tick> agent_ticks(const std::vector<SuiteSummary>& rows) {
  std::vector<Tick> ticks;
  for (const SuiteSummary& row : rows)
    ticks.push_back({double(row.agents), tick_label(row.agents)});
  return ticks;
}

// x from 0 to a margin past the last tick, so that its marker is not on the frame; a tick at 0
// gets the same margin on the left.
Panel make_panel(double left, double width, std::vector<Tick> x_ticks, double y_min, double y_max,
                 int y_ticks) {
  Panel panel{left, kPanelTop, width, kPanelHeight, 0, 1, y_min, y_max, 1, std::move(x_ticks)};
  const double largest = panel.x_ticks.empty() ? 1 : std::max(1.0, panel.x_ticks.back().value);
  const bool tick_at_zero = !panel.x_ticks.empty() && panel.x_ticks.front().value <= 0;
  panel.x_max = largest * 1.08;
  panel.x_min = tick_at_zero ? -largest * 0.06 : 0;
  panel.y_step = nice_step(y_max - y_min, y_ticks);
  panel.y_min = std::floor(y_min / panel.y_step + 1e-9) * panel.y_step;
  panel.y_max = std::ceil(y_max / panel.y_step - 1e-9) * panel.y_step;
  return panel;
}

void draw_success_panel(std::ostringstream& svg, const std::vector<SuiteSummary>& rows,
                        const std::vector<PlotTarget>& targets, double limit_ms) {
  const Panel panel = make_panel(kLeftPanelX, kPanelWidth, agent_ticks(rows), 0, 100, 5);
  Series success{kSuccessColor, false, false, {}};
  for (const SuiteSummary& row : rows)
    success.points.push_back({row.agents, 100 * row.success_rate()});
  draw_axes(svg, panel, "agents n", "success within " + tick_label(limit_ms) + " ms (%)",
            "Success rate");
  draw_series(svg, panel, success);
  draw_targets(svg, panel, targets);
  draw_legend(svg, panel,
              {{"success rate", kSuccessColor, LegendGlyph::circle_line},
               {"target", kTargetColor, LegendGlyph::diamond}});
}

void draw_time_panel(std::ostringstream& svg, const std::vector<SuiteSummary>& rows,
                     const std::vector<PlotTarget>& targets, double limit_ms) {
  // Scaled to the data and targets with some headroom; the limit only when nothing was solved,
  // so that an empty plot still has a meaningful scale.
  double y_max = 0;
  Series median_series{kMedianColor, false, false, {}};
  Series p95_series{kP95Color, true, true, {}};
  for (const SuiteSummary& row : rows) {
    median_series.points.push_back({row.agents, row.median_time_to_first_ms});
    p95_series.points.push_back({row.agents, row.p95_time_to_first_ms});
    y_max = std::max(y_max, row.p95_time_to_first_ms.value_or(0));
  }
  for (const PlotTarget& target : targets) y_max = std::max(y_max, target.value);
  const bool any_solved =
      std::any_of(rows.begin(), rows.end(), [](const SuiteSummary& row) { return row.solved > 0; });
  y_max = any_solved ? std::min(y_max * 1.25, std::max(y_max, limit_ms) * 1.05)
                     : std::max(y_max, limit_ms) * 1.05;
  const Panel panel = make_panel(kRightPanelX, kPanelWidth, agent_ticks(rows), 0, y_max, 5);
  draw_axes(svg, panel, "agents n", "time to first solution (ms)",
            "Time to first solution (solved instances)");
  draw_limit(svg, panel, limit_ms);
  draw_series(svg, panel, median_series);
  draw_series(svg, panel, p95_series);
  draw_targets(svg, panel, targets);
  if (!any_solved) draw_no_data_note(svg, panel);
  draw_legend(svg, panel,
              {{"median", kMedianColor, LegendGlyph::circle_line},
               {"p95", kP95Color, LegendGlyph::square_dashed_line},
               {"time limit", kLimitColor, LegendGlyph::dotted_line},
               {"target", kTargetColor, LegendGlyph::diamond}});
}

// Invalid solutions are bugs; a plot that hides them would misrepresent the success rate.
void draw_invalid_warning(std::ostringstream& svg, double centre_x,
                          const std::vector<SuiteSummary>& rows) {
  int invalid = 0;
  for (const SuiteSummary& row : rows) invalid += row.invalid + row.rejected;
  if (invalid == 0) return;
  draw_text(svg, centre_x, 70,
            "PLANNER BUG: " + std::to_string(invalid) + " invalid or rejected results (see table)",
            "middle", 13, "fill=\"#d62728\" font-weight=\"bold\"");
}

// The document's opening: size, white background, title, caption and any bug warning. The
// caller draws its panels and closes the element with "</svg>".
void begin_document(std::ostringstream& svg, double width, const std::string& title,
                    const std::string& caption, const std::vector<SuiteSummary>& rows) {
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << kHeight
      << "\" viewBox=\"0 0 " << width << " " << kHeight
      << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n";
  svg << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  draw_text(svg, width / 2, 28, title, "middle", 17, "font-weight=\"bold\"");
  draw_text(svg, width / 2, 50, caption, "middle", 12, "fill=\"#555\"");
  draw_invalid_warning(svg, width / 2, rows);
}

std::vector<SuiteSummary> sorted_by_agents(std::vector<SuiteSummary> rows) {
  std::sort(rows.begin(), rows.end(),
            [](const SuiteSummary& a, const SuiteSummary& b) { return a.agents < b.agents; });
  return rows;
}

// An infinite median (half or more unsolved) cannot be drawn; it becomes a gap in the line.
std::optional<double> drawable(const std::optional<double>& value) {
  return value && std::isfinite(*value) ? value : std::nullopt;
}

// "first" at 0, then the checkpoints in ms.
std::vector<Tick> checkpoint_ticks(const AnytimeSummary& anytime) {
  std::vector<Tick> ticks = {{0, "first"}};
  for (const CheckpointRatio& checkpoint : anytime.checkpoints)
    ticks.push_back({checkpoint.at_ms, tick_label(checkpoint.at_ms)});
  return ticks;
}

Series anytime_series(const AnytimeSummary& anytime, const char* color) {
  Series series{color, false, false, {{0, drawable(anytime.median_ratio_first)}}};
  for (const CheckpointRatio& checkpoint : anytime.checkpoints)
    series.points.push_back({checkpoint.at_ms, drawable(checkpoint.median)});
  return series;
}

void draw_anytime_panel(std::ostringstream& svg, const std::vector<SuiteSummary>& rows,
                        const AnytimeTarget& target) {
  std::vector<Series> lines;
  std::vector<LegendEntry> legend;
  double y_max = target.max_ratio;
  bool any_value = false;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const char* color = kLineColors[i % std::size(kLineColors)];
    lines.push_back(anytime_series(*rows[i].anytime, color));
    legend.push_back({"n=" + std::to_string(rows[i].agents), color, LegendGlyph::circle_line});
    for (const auto& [x, value] : lines.back().points) {
      y_max = std::max(y_max, value.value_or(0));
      any_value |= value.has_value();
    }
  }
  // From the lower bound itself, 1, so the distance from optimal reads off directly.
  const Panel panel =
      make_panel(kAnytimePanelX, kAnytimePanelWidth, checkpoint_ticks(*rows.front().anytime), 1,
                 1 + (y_max - 1) * 1.08, 5);
  draw_axes(svg, panel, "time since the call (ms); first = each instance's first solution",
            "median SoC / lower bound", "Median SoC / lower bound over time");
  for (const Series& line : lines) draw_series(svg, panel, line);
  const PlotTarget diamond{target.at_ms, target.max_ratio};
  draw_targets(svg, panel, {diamond});
  if (on_scale(panel, diamond))  // not when the time limit is short of the target's time
    legend.push_back(
        {"target n=" + std::to_string(target.agents) + ": <= " + tick_label(target.max_ratio),
         kTargetColor, LegendGlyph::diamond});
  if (!any_value) draw_no_data_note(svg, panel);
  draw_legend(svg, panel, legend);
}

}  // namespace

std::string arena_plot_svg(const std::vector<SuiteSummary>& rows, const PlotTargets& targets,
                           const std::string& title, const std::string& caption) {
  const std::vector<SuiteSummary> sorted = sorted_by_agents(rows);
  const double limit_ms = sorted.empty() ? 0 : sorted.front().limit_ms;
  std::ostringstream svg;
  begin_document(svg, kWidth, title, caption, sorted);
  draw_success_panel(svg, sorted, targets.success_percent, limit_ms);
  draw_time_panel(svg, sorted, targets.median_time_to_first, limit_ms);
  svg << "</svg>\n";
  return svg.str();
}

std::string anytime_plot_svg(const std::vector<SuiteSummary>& rows, const AnytimeTarget& target,
                             const std::string& title, const std::string& caption) {
  std::vector<SuiteSummary> anytime;
  std::copy_if(rows.begin(), rows.end(), std::back_inserter(anytime),
               [](const SuiteSummary& row) { return row.anytime.has_value(); });
  anytime = sorted_by_agents(std::move(anytime));
  std::ostringstream svg;
  begin_document(svg, kAnytimeWidth, title, caption, anytime);
  if (!anytime.empty()) draw_anytime_panel(svg, anytime, target);
  svg << "</svg>\n";
  return svg.str();
}

}  // namespace lf::bench
