// The fleet load test's report: DIR/report.json (configuration, provenance, goals, planner rate,
// replan times, deadline misses, ground-truth safety, tracking, CPU and memory per process,
// whether the targets held) and its Markdown form, plus the summary printed at the end.
#include "bench/fleet_report.hpp"

#include <cmath>
#include <initializer_list>
#include <optional>
#include <sstream>

#include "bench/bench_report.hpp"
#include "bench/fleet_faults.hpp"
#include "bench/follow_metrics.hpp"
#include "bench/json_cells.hpp"
#include "bench/markdown_table.hpp"

namespace lf::bench {
namespace {

using launcher::PlannerCounters;
using launcher::ProcessOutcome;
using launcher::ProcessUsage;
using nlohmann::json;
using nlohmann::ordered_json;

ordered_json optional_number(const std::optional<double>& value) {
  return value ? ordered_json(std::round(*value * 1000) / 1000) : ordered_json();
}

ordered_json rounded(double value, double scale = 1000) {
  return std::isfinite(value) ? ordered_json(std::round(value * scale) / scale) : ordered_json();
}

// The JSON value at a "/"-path, or null.
json at(const json& document, const std::string& path) {
  const json::json_pointer pointer(path);
  return document.is_object() && document.contains(pointer) ? document.at(pointer) : json();
}

std::optional<double> number_at(const json& document, const std::string& path) {
  const json value = at(document, path);
  return value.is_number() ? std::optional<double>(value.get<double>()) : std::nullopt;
}

ordered_json config_json(const FleetRunSetup& setup, const FleetRunResult& result) {
  const launcher::LaunchOptions& o = setup.launch.options;
  return {{"fleet", setup.launch.fleet_file.string()},
          {"generated", setup.options.robots.has_value()},
          {"robots", setup.launch.fleet.agents.size()},
          {"agent_radius_m", setup.launch.fleet.agent_radius},
          {"pedestrians", o.pedestrians},
          {"pedestrian_accel_mps2", o.pedestrian_accel},
          {"sim_faults", sim_faults_json(setup.options.sim_faults)},
          {"pedestrian_file", o.pedestrian_file},
          {"mode", missions::to_string(o.mode)},
          {"rate_hz", o.rate_hz},
          {"duration_s", o.duration_s},
          {"seed", o.seed},
          {"domain", o.domain},
          {"port", o.port},
          {"db", setup.launch.db_file.string()},
          {"goal_source", result.goal_source}};
}

ordered_json goals_json(const FleetRunResult& result, const std::optional<FleetHistory>& history) {
  const double minutes = result.measured_s / 60.0;
  const long long reached = history ? history->goals_reached : result.live.goals_reached;
  ordered_json goals = {
      {"source", history ? "database" : "goal_events"},
      {"reached", reached},
      {"per_minute",
       minutes > 0 ? rounded(static_cast<double>(reached) / minutes, 100) : ordered_json()},
      {"created", history ? ordered_json(history->goals_created) : ordered_json()},
      {"failed", history ? history->goals_failed : result.live.goals_failed}};
  const json& missiond = result.missiond_summary;
  goals["missiond_goals_per_minute"] = optional_number(number_at(missiond, "/goals_per_minute"));
  return goals;
}

ordered_json planner_json(const FleetRunSetup& setup, const FleetRunResult& result) {
  const PlannerCounters& p = result.planner;
  const double replans = static_cast<double>(p.replans);
  ordered_json planner = {
      {"requested_hz", setup.launch.options.rate_hz},
      {"achieved_hz",
       result.measured_s > 0 ? rounded(replans / result.measured_s, 100) : ordered_json()},
      {"replans", p.replans},
      {"solved", p.solved},
      {"partial", p.partial},
      {"failed", p.failed},
      {"kept", p.kept},
      {"held", p.held},
      {"deadline_misses", p.deadline_misses},
      {"deadline_miss_percent",
       p.replans > 0 ? rounded(100.0 * static_cast<double>(p.deadline_misses) / replans, 100)
                     : ordered_json()},
      {"hedges_dropped", p.hedges_dropped}};
  return planner;
}

ordered_json replan_json(const std::optional<FleetHistory>& history, const std::string& error) {
  if (!history) return {{"plans", 0}, {"error", error}};
  std::vector<double> times;
  for (const PlanTiming& plan : history->plans) times.push_back(plan.solve_ms);
  double sum = 0, max = 0;
  for (double t : times) sum += t, max = std::max(max, t);
  return {{"source", "database (plans.solve_time_ms)"},
          {"plans", times.size()},
          {"p50_ms", optional_number(percentile(times, 0.50))},
          {"p99_ms", optional_number(percentile(times, 0.99))},
          {"max_ms", times.empty() ? ordered_json() : rounded(max)},
          {"mean_ms",
           times.empty() ? ordered_json() : rounded(sum / static_cast<double>(times.size()))}};
}

ordered_json safety_json(const FleetRunResult& result) {
  const json& sim = result.sim_summary;
  json collisions = at(sim, "/collisions/events");  // the first 10 events
  if (collisions.is_array() && collisions.size() > 10)
    collisions = json(collisions.begin(), collisions.begin() + 10);
  return {
      {"source", sim.is_null() ? "none (no lf-sim summary)" : "lf-sim ground truth"},
      {"min_robot_distance_m", optional_number(number_at(sim, "/min_robot_distance_m"))},
      {"min_robot_gap_m", optional_number(number_at(sim, "/min_robot_gap_m"))},
      {"min_obstacle_clearance_m", optional_number(number_at(sim, "/min_obstacle_clearance_m"))},
      {"min_pedestrian_gap_m", optional_number(number_at(sim, "/min_pedestrian_gap_m"))},
      {"collisions_by_kind", at(sim, "/collisions/summary")},
      {"collision_events", optional_number(number_at(sim, "/collision_events"))},
      {"collisions", collisions},
      {"envelope_breaches", at(sim, "/envelope_breaches")},
      {"pedestrian_contacts", at(sim, "/pedestrian_contacts")},
      {"estimated_min_distance_m", rounded(result.live.min_distance_m)},
      {"estimated_collisions", result.live.estimated_collisions}};
}

ordered_json tracking_json(const FleetRunResult& result) {
  const json& sim = result.sim_summary;
  return {{"source", "lf-sim (true position against the plan's reference)"},
          {"rms_m", optional_number(number_at(sim, "/tracking/rms_m"))},
          {"max_m", optional_number(number_at(sim, "/tracking/max_m"))},
          {"p50_m", optional_number(number_at(sim, "/tracking/p50_m"))},
          {"p95_m", optional_number(number_at(sim, "/tracking/p95_m"))},
          {"p99_m", optional_number(number_at(sim, "/tracking/p99_m"))},
          {"quantiles_m", at(sim, "/tracking/quantiles_m")},
          {"samples", optional_number(number_at(sim, "/tracking/samples"))}};
}

// What lf-sim's motion capture did: its latency and loss as it ran them, and the poses it
// published and dropped.
ordered_json motion_capture_json(const FleetRunResult& result) {
  const json& sim = result.sim_summary;
  return {{"source", sim.is_null() ? "none (no lf-sim summary)" : "lf-sim"},
          {"latency_ms", optional_number(number_at(sim, "/settings/latency_ms"))},
          {"pose_loss", optional_number(number_at(sim, "/settings/pose_loss"))},
          {"poses_published", optional_number(number_at(sim, "/run/poses"))},
          {"poses_dropped", optional_number(number_at(sim, "/run/poses_dropped"))}};
}

ordered_json processes_json(const FleetRunResult& result) {
  ordered_json processes = ordered_json::array();
  for (const ProcessOutcome& outcome : result.processes) {
    ordered_json entry = {
        {"name", outcome.name},
        {"pid", outcome.pid},
        {"exit_code", outcome.exit_code ? ordered_json(*outcome.exit_code) : ordered_json()},
        {"killed", outcome.killed},
        {"died_early", outcome.died_early},
        {"log", outcome.log}};
    for (const ProcessUsage& usage : result.usage)
      if (usage.pid == outcome.pid) {
        entry["cpu_samples"] = usage.samples;
        entry["cpu_mean_percent"] = rounded(usage.cpu_mean_percent, 10);
        entry["cpu_max_percent"] = rounded(usage.cpu_max_percent, 10);
        entry["rss_mean_mb"] = rounded(usage.rss_mean_mb, 10);
        entry["rss_max_mb"] = rounded(usage.rss_max_mb, 10);
      }
    processes.push_back(entry);
  }
  return processes;
}

// The number at `path` in `report`, if there is one (a report of an older build may lack it).
template <class Json>
std::optional<double> number_at(const Json& report, std::initializer_list<const char*> path) {
  const Json* at = &report;
  for (const char* key : path) {
    if (!at->is_object() || !at->contains(key)) return std::nullopt;
    at = &(*at)[key];
  }
  return at->is_number() ? std::optional<double>(at->template get<double>()) : std::nullopt;
}

ordered_json yes_if(std::optional<double> value, bool (*good)(double)) {
  return value ? ordered_json(good(*value)) : ordered_json();
}

// Issue 26's targets, which "held" sums up: no robot-robot or robot-static collision, no contact
// with a person at the robot's fault (a person walking into a stopped robot is not one), and
// replans on time; then issue 27's for runs without people. Judged from the measured numbers, so
// that a table of older reports judges them the same way.
template <class Json>
ordered_json targets_json(const Json& report) {
  const auto r_r = number_at(report, {"safety", "collisions_by_kind", "robot_robot_collisions"});
  const auto r_static =
      number_at(report, {"safety", "collisions_by_kind", "robot_obstacle_collisions"});
  const auto at_fault = number_at(report, {"safety", "pedestrian_contacts", "at_fault"});
  const auto misses = number_at(report, {"planner", "deadline_miss_percent"});
  const std::optional<double> robot_collisions =
      r_r && r_static ? std::optional<double>(*r_r + *r_static) : std::nullopt;
  ordered_json targets = {
      {"no_robot_or_static_collision", yes_if(robot_collisions, [](double n) { return n == 0; })},
      {"no_contact_at_fault", yes_if(at_fault, [](double n) { return n == 0; })},
      {"replans_on_time_99_percent",
       yes_if(misses, [](double p) { return p <= 100 * (1 - kOnTimeTarget); })}};
  targets["held"] = targets["no_robot_or_static_collision"] == true &&
                    targets["no_contact_at_fault"] == true &&
                    targets["replans_on_time_99_percent"] == true;
  // Issue 27's, for runs without people (people make robots leave their plans on purpose): the
  // robots fly their plans to within 5 cm (p99), and their centres never come closer than
  // 2r - 0.02 m. Null for runs with people.
  const auto people = number_at(report, {"config", "pedestrians"});
  const auto p99 = number_at(report, {"tracking", "p99_m"});
  const auto closest = number_at(report, {"safety", "min_robot_distance_m"});
  const auto radius = number_at(report, {"config", "agent_radius_m"});
  if (people && *people == 0) {
    targets["tracking_p99_within_5cm"] = yes_if(p99, [](double e) { return e <= 0.05; });
    targets["centres_at_least_2r_minus_2cm"] =
        radius && closest ? ordered_json(*closest >= 2 * *radius - 0.02) : ordered_json();
  } else {
    targets["tracking_p99_within_5cm"] = nullptr;
    targets["centres_at_least_2r_minus_2cm"] = nullptr;
  }
  return targets;
}

// "robot-robot / robot-obstacle / robot-pedestrian" envelope breaches; "-" before lf-sim counted
// them.
std::string breaches_cell(const json& safety) {
  const json breaches = safety.value("envelope_breaches", json());
  if (!breaches.is_object()) return "-";
  return cell(breaches.value("robot_robot", json()), 0)
      .append(" / ")
      .append(cell(breaches.value("robot_obstacle", json()), 0))
      .append(" / ")
      .append(cell(breaches.value("robot_pedestrian", json()), 0));
}

// A count of lf-sim's pedestrian_contacts ("contacts" or "at_fault"); "-" before it counted them.
std::string contacts_cell(const json& safety, const char* field) {
  const json contacts = safety.is_object() ? safety.value("pedestrian_contacts", json()) : json();
  return contacts.is_object() ? cell(contacts.value(field, json()), 0) : std::string("-");
}

std::string centimetres(const json& metres) {
  return metres.is_number() ? fixed_decimals(metres.get<double>() * 100, 1) : std::string("-");
}

std::string yes_no(const json& value) {
  return value.is_boolean() ? (value.get<bool>() ? "yes" : "**no**") : "-";
}

// The formation against its target after the settling time (--mode follow --target).
ordered_json follow_json(const FleetRunSetup& setup, const FleetRunResult& result) {
  FollowSpec spec;
  spec.target = setup.options.target;
  const auto radius = number_at(result.missiond_summary, "/settings/follow_radius");
  spec.radius = radius.value_or(setup.options.follow_radius.value_or(spec.radius));
  spec.from_sim_s = result.sim_started_before_window_s + setup.options.follow_settle_s;
  return follow_metrics_json((setup.launch.out_dir / "recording.json").string(), spec);
}

}  // namespace

ordered_json fleet_report_json(const FleetRunSetup& setup, const FleetRunResult& result,
                               const std::optional<FleetHistory>& history,
                               const std::string& history_error,
                               const FleetProvenance& provenance) {
  // lf-sim's clock (--lose-tracking, its series) is this much ahead of the window's.
  const ordered_json sim_lead_s = rounded(result.sim_started_before_window_s, 10);
  ordered_json report = {{"tool", "lf-bench-fleet"},
                         {"provenance",
                          {{"machine", provenance.machine},
                           {"date_utc", provenance.date_utc},
                           {"commit", provenance.commit},
                           {"command", provenance.command}}},
                         {"config", config_json(setup, result)},
                         {"completed", result.completed()},
                         {"stopped_by", result.stopped_by},
                         {"failure", result.failure},
                         {"measured_s", rounded(result.measured_s, 10)},
                         {"window_ms", {result.window_start_ms, result.window_end_ms}},
                         {"sim_started_before_window_s", sim_lead_s},
                         {"goals", goals_json(result, history)},
                         {"planner", planner_json(setup, result)},
                         {"replan_time", replan_json(history, history_error)},
                         {"safety", safety_json(result)},
                         {"tracking", tracking_json(result)},
                         {"motion_capture", motion_capture_json(result)},
                         {"pedestrians",
                          {{"requested", setup.launch.options.pedestrians},
                           {"seen_on_server_max", result.pedestrians_seen_max}}},
                         {"processes", processes_json(result)}};
  if (setup.launch.options.mode == missions::MissionMode::follow && !setup.options.target.empty())
    report["follow"] = follow_json(setup, result);
  report["targets"] = targets_json(report);
  report["files"] = {
      {"report_md", "report.md"},
      {"plot", "plot.svg"},
      {"recording", "recording.json"},
      {"sim_summary", "sim-summary.json"},
      {"missiond_summary", result.missiond_summary.is_null() ? "" : "missiond-summary.json"},
      {"db", setup.launch.db_file.string()}};
  report["missiond"] = result.missiond_summary;
  return report;
}

std::string fleet_runs_table(const std::vector<std::pair<std::string, json>>& reports) {
  using Row = std::pair<std::string, json>;
  const std::vector<TableColumn<Row>> columns = {
      {"run", [](const Row& r) { return r.first; }, true},
      {"robots", [](const Row& r) { return cell(r.second["config"]["robots"], 0); }},
      {"peds (accel m/s^2)",
       [](const Row& r) {
         const json& config = r.second["config"];
         std::string peds = cell(r.second["pedestrians"]["requested"], 0);
         if (config.value("pedestrians", 0) > 0 && config.contains("pedestrian_accel_mps2"))
           peds += " (" + cell(config["pedestrian_accel_mps2"], 1) + ")";
         return peds;
       }},
      {"mode", [](const Row& r) { return r.second["config"]["mode"].get<std::string>(); }, true},
      {"faults",
       [](const Row& r) { return sim_faults_text(r.second["config"].value("sim_faults", json())); },
       true},
      {"s", [](const Row& r) { return cell(r.second["measured_s"], 0); }},
      {"goals", [](const Row& r) { return cell(r.second["goals"]["reached"], 0); }},
      {"goals/min", [](const Row& r) { return cell(r.second["goals"]["per_minute"], 1); }},
      {"planner Hz (of)",
       [](const Row& r) {
         return cell(r.second["planner"]["achieved_hz"], 2) + " (" +
                cell(r.second["planner"]["requested_hz"], 0) + ")";
       }},
      {"replan p50 / p99 ms",
       [](const Row& r) {
         return pair_cell(r.second["replan_time"]["p50_ms"], r.second["replan_time"]["p99_ms"], 1);
       }},
      {"deadline misses",
       [](const Row& r) {
         return cell(r.second["planner"]["deadline_misses"], 0) + " (" +
                cell(r.second["planner"]["deadline_miss_percent"], 2) + " %)";
       }},
      {"min distance m",
       [](const Row& r) { return cell(r.second["safety"]["min_robot_distance_m"], 3); }},
      {"collisions", [](const Row& r) { return cell(r.second["safety"]["collision_events"], 0); }},
      {"breaches r-r / r-obst / r-ped",
       [](const Row& r) { return breaches_cell(r.second["safety"]); }},
      {"contacts", [](const Row& r) { return contacts_cell(r.second["safety"], "contacts"); }},
      {"at fault", [](const Row& r) { return contacts_cell(r.second["safety"], "at_fault"); }},
      {"min gap r-obst / r-ped m",
       [](const Row& r) {
         const json& safety = r.second["safety"];
         return pair_cell(safety.value("min_obstacle_clearance_m", json()),
                          safety.value("min_pedestrian_gap_m", json()), 3);
       }},
      {"tracking p50 / p99 cm",
       [](const Row& r) {
         return pair_cell(r.second["tracking"]["p50_m"],
                          r.second["tracking"].value("p99_m", json()), 1, 100);
       }},
      {"tracking RMS / max cm",
       [](const Row& r) {
         return pair_cell(r.second["tracking"]["rms_m"], r.second["tracking"]["max_m"], 1, 100);
       }},
      {"targets held", [](const Row& r) { return yes_no(targets_json(r.second)["held"]); }}};
  return render_markdown_table(columns, reports);
}

std::string fleet_process_table(const json& report) {
  const std::vector<TableColumn<json>> columns = {
      {"process", [](const json& p) { return p["name"].get<std::string>(); }, true},
      {"CPU mean %", [](const json& p) { return cell(p.value("cpu_mean_percent", json()), 1); }},
      {"CPU max %", [](const json& p) { return cell(p.value("cpu_max_percent", json()), 1); }},
      {"RSS mean MB", [](const json& p) { return cell(p.value("rss_mean_mb", json()), 1); }},
      {"RSS max MB", [](const json& p) { return cell(p.value("rss_max_mb", json()), 1); }},
      {"samples", [](const json& p) { return cell(p.value("cpu_samples", json()), 0); }},
      {"exit", [](const json& p) {
         return cell(p["exit_code"], 0) + (p["killed"].get<bool>() ? " (SIGKILL)" : "");
       }}};
  std::vector<json> rows(report["processes"].begin(), report["processes"].end());
  return render_markdown_table(columns, rows);
}

std::string fleet_report_markdown(const json& report) {
  const json& p = report["provenance"];
  std::ostringstream out;
  out << "Machine: " << p["machine"].get<std::string>()
      << " | Date (UTC): " << p["date_utc"].get<std::string>()
      << " | Commit: " << p["commit"].get<std::string>() << " | Command: `"
      << p["command"].get<std::string>() << "`\n\n";
  out << fleet_runs_table({{"run", report}}) << "\n" << fleet_process_table(report) << "\n";
  if (const std::string follow = follow_table({{"run", report}}); !follow.empty())
    out << follow << "\n";
  const json& t = report["targets"];
  out << "Targets: no robot-robot or robot-static collision "
      << yes_no(t["no_robot_or_static_collision"]) << ", no contact at the robot's fault "
      << yes_no(t["no_contact_at_fault"]) << ", >= 99 % of replans on time "
      << yes_no(t["replans_on_time_99_percent"]) << ". Goals from "
      << report["config"]["goal_source"].get<std::string>() << "; stopped by "
      << report["stopped_by"].get<std::string>() << ".\n";
  if (!report["failure"].get<std::string>().empty())
    out << "\n**Failure:** " << report["failure"].get<std::string>() << "\n";
  return out.str();
}

std::string fleet_summary_text(const json& report) {
  std::ostringstream out;
  const json& g = report["goals"];
  const json& planner = report["planner"];
  const json& replan = report["replan_time"];
  const json& safety = report["safety"];
  const json& tracking = report["tracking"];
  out << "run: " << cell(report["measured_s"], 0) << " s measured, stopped by "
      << report["stopped_by"].get<std::string>() << "\n";
  const std::string faults = sim_faults_text(report["config"].value("sim_faults", json()));
  if (faults != "-") {
    const json capture = report.value("motion_capture", json::object());
    out << "faults (lf-sim): " << faults << "; " << cell(capture.value("poses_dropped", json()), 0)
        << " poses dropped of " << cell(capture.value("poses_published", json()), 0)
        << " published\n";
  }
  out << "goals: " << cell(g["reached"], 0) << " reached, " << cell(g["per_minute"], 1)
      << " per minute\n";
  out << "planner: " << cell(planner["achieved_hz"], 2) << " Hz of "
      << cell(planner["requested_hz"], 0) << ", replan p50 "
      << cell(replan.value("p50_ms", json()), 1) << " ms, p99 "
      << cell(replan.value("p99_ms", json()), 1) << " ms, " << cell(planner["deadline_misses"], 0)
      << " deadline misses (" << cell(planner["deadline_miss_percent"], 2) << " %)\n";
  const json kinds = safety.value("collisions_by_kind", json());
  out << "safety: min robot distance " << cell(safety["min_robot_distance_m"], 3) << " m, "
      << cell(safety["collision_events"], 0) << " collisions";
  if (kinds.is_object())
    out << " (" << cell(kinds.value("robot_robot_collisions", json()), 0) << " robot-robot, "
        << cell(kinds.value("robot_obstacle_collisions", json()), 0) << " robot-obstacle, "
        << cell(kinds.value("robot_moving_collisions", json()), 0) << " robot-pedestrian)";
  out << "; envelope breaches (r-r / r-obst / r-ped) " << breaches_cell(safety)
      << ", contacts with people " << contacts_cell(safety, "contacts") << " ("
      << contacts_cell(safety, "at_fault") << " at fault)"
      << ", min gap to obstacles " << cell(safety.value("min_obstacle_clearance_m", json()), 3)
      << " m, to people " << cell(safety.value("min_pedestrian_gap_m", json()), 3)
      << " m (lf-sim ground truth)\n";
  out << "tracking: p50 " << centimetres(tracking["p50_m"]) << " cm, p95 "
      << centimetres(tracking["p95_m"]) << " cm, RMS " << centimetres(tracking["rms_m"])
      << " cm, max " << centimetres(tracking["max_m"]) << " cm\n";
  if (report.contains("follow")) {
    const json& follow = report["follow"];
    const json slot = follow.value("slot_error_m", json::object());
    const json radius = follow.value("radius_error_m", json::object());
    if (follow.value("error", std::string()).empty())
      out << "follow: slot error p50 " << cell(slot.value("p50", json()), 1, 100) << " cm, p95 "
          << cell(slot.value("p95", json()), 1, 100) << " cm, radius error p95 "
          << cell(radius.value("p95", json()), 1, 100) << " cm, min gap to the target "
          << cell(follow.value("min_target_gap_m", json()), 3) << " m\n";
    else
      out << "follow: not measured: " << follow["error"].get<std::string>() << "\n";
  }
  out << "targets held: " << (report["targets"]["held"] == true ? "yes" : "no") << "\n";
  if (!report["failure"].get<std::string>().empty())
    out << "failure: " << report["failure"].get<std::string>() << "\n";
  return out.str();
}

std::vector<std::pair<double, double>> wait_against_distance(const json& missiond) {
  const auto records_in = [](const json& array) {
    std::vector<std::pair<double, double>> points;
    if (!array.is_array() || array.empty() || !array.front().is_object()) return points;
    for (const json& record : array) {
      const json distance = record.value("distance_m", json()),
                 waited = record.value("waited_s", json());
      if (distance.is_number() && waited.is_number())
        points.emplace_back(distance.get<double>(), waited.get<double>());
    }
    return points;
  };
  if (!missiond.is_object()) return {};
  for (const auto& item : missiond.items()) {
    if (auto points = records_in(item.value()); !points.empty()) return points;
    if (item.value().is_object())
      for (const auto& inner : item.value().items())
        if (auto points = records_in(inner.value()); !points.empty()) return points;
  }
  return {};
}

}  // namespace lf::bench
