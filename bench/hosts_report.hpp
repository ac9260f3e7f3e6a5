// The report of the benchmark across hosts: fleet sizes against the planner's rate, discovery
// times, bytes per topic and per host link, plan sizes against waypoints, and the participant
// limit, each a Markdown table with medians over seeds (bench/README.md, "Across hosts").
#pragma once

#include <string>
#include <vector>

#include "bench/hosts_participants.hpp"
#include "bench/hosts_run.hpp"

namespace lf::bench {

struct HostsReport {
  std::string machine, date, commit, command;
  double rate_hz = 10;
  std::vector<HostsRunResult> runs;
  std::vector<ParticipantLimit> limits;
};

std::string render_hosts_report(const HostsReport& report);

nlohmann::json to_json(const HostsReport& report);
HostsReport hosts_report_from_json(const nlohmann::json& json);

}  // namespace lf::bench
