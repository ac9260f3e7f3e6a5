// Dependency-free SVG plots: the arena suite (success rate vs n and time to first solution,
// median and p95, vs n) and the anytime suite (median SoC/LB over time, one line per n), with
// the paper's targets marked.
#pragma once

#include <string>
#include <vector>

#include "bench/bench_report.hpp"

namespace lf::bench {

// One performance target drawn as a hollow diamond, e.g. "n=32: >= 99 %".
struct PlotTarget {
  double x = 0;  // agents n; in the anytime plot, ms since the call
  double value = 0;
};

// The anytime target: median SoC/LB of n = agents at most max_ratio at_ms after the call.
struct AnytimeTarget {
  int agents = 0;
  double at_ms = 0;
  double max_ratio = 0;
};

struct PlotTargets {
  std::vector<PlotTarget> success_percent;       // minimum success rate, percent
  std::vector<PlotTarget> median_time_to_first;  // maximum median time to first, ms
};

// `rows` are the arena summaries in any order; `caption` (machine, date, commit) goes under the
// title. Renders an empty-data note instead of points where nothing was solved.
std::string arena_plot_svg(const std::vector<SuiteSummary>& rows, const PlotTargets& targets,
                           const std::string& title, const std::string& caption);

// `rows` are the anytime summaries in any order (rows without SuiteSummary::anytime are
// skipped). The x axis is time since the call with each instance's first solution at 0; an
// infinite median (half or more unsolved) leaves a gap in its line.
std::string anytime_plot_svg(const std::vector<SuiteSummary>& rows, const AnytimeTarget& target,
                             const std::string& title, const std::string& caption);

}  // namespace lf::bench
