// The tracking benchmark's Markdown report and JSON record: per run the RMS and max tracking error,
// the ground-truth minimum distance against 2r - 2 max error, collisions and goals; the targets.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bench/tracking_case.hpp"

namespace lf::bench {

// Issue 27's targets for plans flown as planned: the largest tracking error, and how much closer
// than 2r flown centres may come.
inline constexpr double kTargetMax = 0.05;        // m
inline constexpr double kTargetCloseness = 0.02;  // m below 2r

struct TrackingProvenance {
  std::string machine;
  std::string date;
  std::string commit;
  std::string command;
};

// Loud lines for every target a run misses (RMS above 5 cm, min distance below 2r - 2 max error,
// a collision, a goal not reached); empty when every target is met.
std::vector<std::string> missed_targets(const std::vector<TrackingCase>& runs);

std::string tracking_markdown(const std::vector<TrackingCase>& runs,
                              const TrackingProvenance& provenance);

// Provenance and, per run, the numbers of the table plus the per-robot tracking statistics.
nlohmann::json tracking_json(const std::vector<TrackingCase>& runs,
                             const TrackingProvenance& provenance);

}  // namespace lf::bench
