// The tracking benchmark's SVG: per run the planned (dashed) and flown (solid) xy paths of every
// robot over the obstacles, then the fleet's RMS and max tracking error over time for every run.
#pragma once

#include <string>
#include <vector>

#include "bench/tracking_case.hpp"

namespace lf::bench {

std::string tracking_plot_svg(const std::vector<TrackingCase>& runs, const std::string& title,
                              const std::string& caption);

}  // namespace lf::bench
