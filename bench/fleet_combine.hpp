// lf-bench-fleet --combine: finished runs' report.json files into one results table (Markdown
// and JSON) and the wait-against-distance scatter of every run with per-goal records.
#pragma once

#include <string>

#include "bench/fleet_options.hpp"
#include "bench/fleet_report.hpp"

namespace lf::bench {

// Writes the files the options name; throws std::runtime_error naming an unreadable report.
void combine_fleet_reports(const FleetBenchOptions& options, const FleetProvenance& provenance);

}  // namespace lf::bench
