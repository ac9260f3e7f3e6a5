// A dependency-free SVG plot of the arena suite: success rate vs n and time to first solution
// (median and p95) vs n, with the paper's targets marked.
#pragma once

#include <string>
#include <vector>

#include "bench/bench_report.hpp"

namespace lf::bench {

// One performance target drawn as a hollow diamond, e.g. "n=32: >= 99 %".
struct PlotTarget {
  int agents = 0;
  double value = 0;
};

struct PlotTargets {
  std::vector<PlotTarget> success_percent;       // minimum success rate, percent
  std::vector<PlotTarget> median_time_to_first;  // maximum median time to first, ms
};

// `rows` are the arena summaries in any order; `caption` (machine, date, commit) goes under the
// title. Renders an empty-data note instead of points where nothing was solved.
std::string arena_plot_svg(const std::vector<SuiteSummary>& rows, const PlotTargets& targets,
                           const std::string& title, const std::string& caption);

}  // namespace lf::bench
