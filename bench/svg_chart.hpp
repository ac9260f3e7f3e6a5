// Dependency-free SVG line charts for benchmark plots: framed panels with 1-2-5 ticks, polylines,
// labelled reference lines and legends, on a titled page.
#pragma once

#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace lf::bench {

// A data range and its tick interval.
struct AxisRange {
  double min = 0;
  double max = 1;
  double step = 1;
};

// [lo, hi] widened to multiples of a 1, 2 or 5 times a power of ten giving about `intervals`
// intervals; a degenerate range is widened to one step.
AxisRange nice_axis(double lo, double hi, int intervals);

// A panel on the page (pixels) and the data ranges it shows.
struct ChartArea {
  double left = 0, top = 0, width = 0, height = 0;
  AxisRange x, y;

  double px(double value) const { return left + width * (value - x.min) / (x.max - x.min); }
  double py(double value) const { return top + height * (1 - (value - y.min) / (y.max - y.min)); }
};

struct Stroke {
  std::string color = "black";
  double width = 1.5;
  std::string dash;  // an SVG stroke-dasharray, e.g. "4 3"; empty for solid
  double opacity = 1;
};

struct ChartLegendEntry {
  std::string label;
  Stroke stroke;
};

using ChartPoints = std::vector<std::pair<double, double>>;

class SvgChartDocument {
 public:
  // A white page with the title and, under it, a grey caption.
  SvgChartDocument(double width, double height, const std::string& title,
                   const std::string& caption);

  // `attributes` are extra SVG attributes, e.g. "fill=\"#d62728\"".
  void text(double x, double y, const std::string& text, int size = 13,
            const std::string& anchor = "middle", const std::string& attributes = "");
  // Frame, grid, ticks on both axes, the axis labels and the panel title.
  void axes(const ChartArea& area, const std::string& title, const std::string& x_label,
            const std::string& y_label);
  // Points outside the y range are drawn on its edge: callers say how many they clipped.
  void polyline(const ChartArea& area, const ChartPoints& points, const Stroke& stroke);
  // A line across the panel at data height y, labelled at its right end, above the line or
  // (so that two close lines can both be read) below it.
  void horizontal_line(const ChartArea& area, double y, const Stroke& stroke,
                       const std::string& label, bool label_below = false);
  // One row under the panel's x label, so that it never hides data.
  void legend(const ChartArea& area, const std::vector<ChartLegendEntry>& entries);
  // The document, closed.
  std::string finish();

 private:
  void line(double x0, double y0, double x1, double y1, const Stroke& stroke);

  std::ostringstream svg_;
};

}  // namespace lf::bench
