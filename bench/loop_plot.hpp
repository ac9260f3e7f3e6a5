// The closed-loop plot: for each (n, rate), the replan time of every cycle against the deadline
// and the goals reached over simulated time, one line per mode.
#pragma once

#include <string>
#include <vector>

#include "bench/loop_run.hpp"

namespace lf::bench {

// `runs` in any order; `caption` (machine, date, commit) goes under the title.
std::string loop_plot_svg(const std::vector<LoopRun>& runs, const std::string& title,
                          const std::string& caption);

}  // namespace lf::bench
