#include "bench/svg_chart.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "planner/io/svg.hpp"

namespace lf::bench {
namespace {

std::string pixels(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", value);
  return buffer;
}

// Shortest form, so 20 prints as "20" and 2.5 as "2.5".
std::string tick_label(double value) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", std::abs(value) < 1e-12 ? 0.0 : value);
  return buffer;
}

double nice_step(double range, int intervals) {
  const double raw = range / std::max(intervals, 1);
  const double magnitude = std::pow(10, std::floor(std::log10(raw)));
  const double fraction = raw / magnitude;
  const double nice = fraction <= 1 ? 1 : fraction <= 2 ? 2 : fraction <= 5 ? 5 : 10;
  return nice * magnitude;
}

std::string stroke_attributes(const Stroke& stroke) {
  std::string attributes =
      "stroke=\"" + stroke.color + "\" stroke-width=\"" + pixels(stroke.width) + "\" fill=\"none\"";
  if (!stroke.dash.empty()) attributes += " stroke-dasharray=\"" + stroke.dash + "\"";
  if (stroke.opacity < 1) attributes += " stroke-opacity=\"" + pixels(stroke.opacity) + "\"";
  return attributes;
}

// Rough width of a 12 px sans-serif label; only used to space legend entries.
double label_width(const std::string& label) {
  return 6.8 * static_cast<double>(label.size());
}

std::vector<double> ticks_of(const AxisRange& range) {
  std::vector<double> ticks;
  const int steps = static_cast<int>(std::lround((range.max - range.min) / range.step));
  for (int i = 0; i <= steps; ++i) ticks.push_back(range.min + i * range.step);
  return ticks;
}

}  // namespace

AxisRange nice_axis(double lo, double hi, int intervals) {
  if (!(hi > lo)) hi = lo + 1;
  const double step = nice_step(hi - lo, intervals);
  return {std::floor(lo / step + 1e-9) * step, std::ceil(hi / step - 1e-9) * step, step};
}

SvgChartDocument::SvgChartDocument(double width, double height, const std::string& title,
                                   const std::string& caption) {
  svg_ << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
       << "\" viewBox=\"0 0 " << width << " " << height
       << "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\">\n"
       << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  text(width / 2, 28, title, 17, "middle", "font-weight=\"bold\"");
  text(width / 2, 50, caption, 12, "middle", "fill=\"#555\"");
}

void SvgChartDocument::text(double x, double y, const std::string& text, int size,
                            const std::string& anchor, const std::string& attributes) {
  svg_ << "<text x=\"" << pixels(x) << "\" y=\"" << pixels(y) << "\" font-size=\"" << size
       << "\" text-anchor=\"" << anchor << "\" " << attributes << ">" << planner::escape_xml(text)
       << "</text>\n";
}

void SvgChartDocument::line(double x0, double y0, double x1, double y1, const Stroke& stroke) {
  svg_ << "<line x1=\"" << pixels(x0) << "\" y1=\"" << pixels(y0) << "\" x2=\"" << pixels(x1)
       << "\" y2=\"" << pixels(y1) << "\" " << stroke_attributes(stroke) << "/>\n";
}

void SvgChartDocument::axes(const ChartArea& area, const std::string& title,
                            const std::string& x_label, const std::string& y_label) {
  const double bottom = area.top + area.height;
  const double right = area.left + area.width;
  const Stroke grid{"#e0e0e0", 1, ""}, tick{"black", 1, ""};
  for (const double value : ticks_of(area.y)) {
    const double y = area.py(value);
    line(area.left, y, right, y, grid);
    line(area.left - 5, y, area.left, y, tick);
    text(area.left - 8, y + 4, tick_label(value), 12, "end");
  }
  for (const double value : ticks_of(area.x)) {
    const double x = area.px(value);
    line(x, bottom, x, bottom + 5, tick);
    text(x, bottom + 19, tick_label(value), 12);
  }
  svg_ << "<rect x=\"" << pixels(area.left) << "\" y=\"" << pixels(area.top) << "\" width=\""
       << pixels(area.width) << "\" height=\"" << pixels(area.height)
       << "\" fill=\"none\" stroke=\"black\"/>\n";
  text(area.left + area.width / 2, bottom + 40, x_label);
  const double label_x = area.left - 50, label_y = area.top + area.height / 2;
  text(label_x, label_y, y_label, 13, "middle",
       "transform=\"rotate(-90 " + pixels(label_x) + " " + pixels(label_y) + ")\"");
  text(area.left + area.width / 2, area.top - 10, title, 14, "middle", "font-weight=\"bold\"");
}

void SvgChartDocument::polyline(const ChartArea& area, const ChartPoints& points,
                                const Stroke& stroke) {
  if (points.empty()) return;
  svg_ << "<polyline " << stroke_attributes(stroke) << " stroke-linejoin=\"round\" points=\"";
  for (const auto& [x, y] : points)
    svg_ << pixels(area.px(x)) << "," << pixels(area.py(std::clamp(y, area.y.min, area.y.max)))
         << " ";
  svg_ << "\"/>\n";
}

void SvgChartDocument::horizontal_line(const ChartArea& area, double y, const Stroke& stroke,
                                       const std::string& label, bool label_below) {
  const double py = area.py(y);
  line(area.left, py, area.left + area.width, py, stroke);
  // A white halo keeps the label readable over data lines.
  text(area.left + area.width - 6, label_below ? py + 14 : py - 5, label, 11, "end",
       "fill=\"" + stroke.color + "\" stroke=\"white\" stroke-width=\"3\" paint-order=\"stroke\"");
}

void SvgChartDocument::legend(const ChartArea& area, const std::vector<ChartLegendEntry>& entries) {
  constexpr double kGlyph = 28, kGap = 6, kSpacing = 18;
  double total = -kSpacing;
  for (const ChartLegendEntry& entry : entries)
    total += kGlyph + kGap + label_width(entry.label) + kSpacing;
  double x = area.left + (area.width - total) / 2;
  const double y = area.top + area.height + 62;
  for (const ChartLegendEntry& entry : entries) {
    Stroke glyph = entry.stroke;
    glyph.width = std::max(glyph.width, 2.0);
    line(x, y, x + kGlyph, y, glyph);
    text(x + kGlyph + kGap, y + 4, entry.label, 12, "start");
    x += kGlyph + kGap + label_width(entry.label) + kSpacing;
  }
}

std::string SvgChartDocument::finish() {
  svg_ << "</svg>\n";
  return svg_.str();
}

}  // namespace lf::bench
