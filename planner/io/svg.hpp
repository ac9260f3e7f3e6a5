// Top-down SVG drawings of an instance and, optionally, its solution paths (x right, y up).
// For eyeballing plans and for docs; no dependencies beyond the instance types.
#pragma once

#include <string>
#include <vector>

#include "planner/instance.hpp"

namespace lf::planner {

struct SvgOptions {
  double width_px = 800;  // of the workspace rectangle plus margins; height follows the aspect
  bool agent_ids = true;  // label each start with the agent's id
};

// Workspace, obstacles (OctoMap occupied leaves as grey squares), starts at each agent's radius
// (multirotors as hollow circles, ground robots as hollow squares, with a legend when the fleet
// has both), goals as crosses inside r_t circles, and `paths` (may be empty) one colour per agent.
// Text safe inside SVG/XML elements and attributes.
std::string escape_xml(const std::string& text);

std::string render_svg(const Instance& instance, const std::vector<Path>& paths = {},
                       const SvgOptions& options = {});

}  // namespace lf::planner
