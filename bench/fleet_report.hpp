// The fleet load test's report: DIR/report.json (configuration, provenance, goals, planner rate,
// replan times, deadline misses, ground-truth safety, tracking, CPU and memory per process,
// whether the targets held) and its Markdown form, plus the summary printed at the end.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "bench/fleet_bench_run.hpp"
#include "bench/fleet_history.hpp"

namespace lf::bench {

struct FleetProvenance {
  std::string machine, date_utc, commit, command;
};

// Targets: zero collisions and at least this share of replans within their period.
inline constexpr double kOnTimeTarget = 0.99;

// `history` is empty when the database could not be read (`history_error` says why).
nlohmann::ordered_json fleet_report_json(const FleetRunSetup& setup, const FleetRunResult& result,
                                         const std::optional<FleetHistory>& history,
                                         const std::string& history_error,
                                         const FleetProvenance& provenance);
// One row per named report, the columns of bench/README.md.
std::string fleet_runs_table(const std::vector<std::pair<std::string, nlohmann::json>>& reports);
// A report's process table: CPU mean/max (% of one core) and RSS mean/max per process.
std::string fleet_process_table(const nlohmann::json& report);
// report.md: provenance, the run's row, its processes and its targets.
std::string fleet_report_markdown(const nlohmann::json& report);
// The few lines printed when the run ends.
std::string fleet_summary_text(const nlohmann::json& report);
// The per-goal (distance_m, waited_s) pairs of lf-missiond's summary: the first array of
// objects with both fields, at the top level or one level down; empty when there is none.
std::vector<std::pair<double, double>> wait_against_distance(const nlohmann::json& missiond);

}  // namespace lf::bench
