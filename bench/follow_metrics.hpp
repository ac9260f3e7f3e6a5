// How well a formation follows its target (the LF paper's "Target Following with Ground Robots"),
// from lf-sim's ground-truth recording: each robot's distance from its slot round the target's
// true position, the formation's radius error and the closest approach to the target, after a
// settling time; and the table row that shows them.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace lf::bench {

struct FollowSpec {
  std::string target;     // the recording's scripted obstacle the robots follow
  double radius = 1.0;    // of the formation, m
  double from_sim_s = 0;  // measure samples from this time of lf-sim's clock on (settled)
};

// report.json's "follow": `slot_error_m` and `radius_error_m` (p50, p95, max over every robot
// and sample), `robots` (each robot's p50, p95, max slot error), `min_target_gap_m` (surface to
// surface, robots as spheres of the recording's agent radius), `samples`; `error` says why
// nothing was measured (no such target, nothing after the settling time).
//
// A robot's slot is the one the mission would give it: the slots are evenly spaced on the circle
// of `radius` round the target's true position (lf-missiond's circle_slots, the first at +x),
// and robots go to slots by the least total squared distance (assign_slots).
nlohmann::ordered_json follow_metrics_json(const nlohmann::json& recording, const FollowSpec& spec);
// The same from a recording file; a missing or unreadable file is an `error`.
nlohmann::ordered_json follow_metrics_json(const std::string& recording_file,
                                           const FollowSpec& spec);

// The Markdown table of the reports with a "follow" section: one row each; empty without any.
std::string follow_table(const std::vector<std::pair<std::string, nlohmann::json>>& reports);

}  // namespace lf::bench
