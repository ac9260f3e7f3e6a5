// lf-missiond's output: the progress line every --report-every-s, the summary at the end (text on
// stdout, JSON for --summary-out) with settings, counts, goals per minute and per-goal records.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "clients/missiond/mission.hpp"
#include "clients/missiond/missiond_options.hpp"

namespace lf::missions {

// How the run went, beyond the mission's own statistics.
struct RunFacts {
  std::string ended_by;   // signal, duration, goals
  Seconds elapsed_s = 0;  // since lf-missiond started
  int reconnections = 0;
  std::int64_t dropped_events = 0;  // goal events the server discarded (we read too slowly)
};

// "12.0 s: reached 8, 40.0 goals/min (40.0 over the last 60 s), in flight 4, failed 0".
std::string progress_line(const Mission& mission, Seconds now);
// "3.0 s: waiting for robots cf03, cf04 (2 of 4 appeared)".
std::string waiting_line(const std::vector<std::string>& missing, std::size_t robots, Seconds now);

nlohmann::ordered_json summary_json(const MissiondOptions& options, const Mission& mission,
                                    Seconds now, const RunFacts& facts);
// A few lines for people, from summary_json.
std::string summary_text(const nlohmann::ordered_json& summary);

}  // namespace lf::missions
