#include "bench/tracking_report.hpp"

#include <cmath>
#include <sstream>

#include "bench/markdown_table.hpp"

namespace lf::bench {
namespace {

std::string yes_no(bool value) {
  return value ? "yes" : "**no**";
}

std::string settings_of(const TrackingCase& run) {
  const nlohmann::json& s = run.summary["settings"];
  std::ostringstream text;
  text << "noise " << shortest_number(1000 * s.value("pose_noise_m", 0.0)) << " mm, latency "
       << shortest_number(s.value("latency_ms", 0.0)) << " ms";
  if (s.value("gust_std_mps", 0.0) > 0)
    text << ", gusts " << shortest_number(s["gust_std_mps"]) << " m/s";
  const nlohmann::json wind = s.value("wind_mps", nlohmann::json::array());
  if (wind.is_array() && wind.size() == 3 && (wind[0] != 0 || wind[1] != 0 || wind[2] != 0)) {
    text << ", wind (" << shortest_number(wind[0]) << ", " << shortest_number(wind[1]) << ", "
         << shortest_number(wind[2]) << ") m/s";
  }
  if (s.value("mass_mismatch", 0.0) != 0) {
    text << ", mass " << (s["mass_mismatch"].get<double>() > 0 ? "+" : "")
         << shortest_number(100 * s["mass_mismatch"].get<double>()) << " %";
  }
  return text.str();
}

std::vector<TableColumn<TrackingCase>> columns() {
  using Run = TrackingCase;
  return {
      {"run", [](const Run& r) { return r.files.name; }, true},
      {"robots", [](const Run& r) { return std::to_string(r.robots) + " " + r.kind; }, true},
      {"simulated", [](const Run& r) { return settings_of(r); }, true},
      {"RMS error cm", [](const Run& r) { return fixed_decimals(100 * r.rms, 2); }},
      {"max error cm", [](const Run& r) { return fixed_decimals(100 * r.max, 2); }},
      {"min distance m", [](const Run& r) { return fixed_decimals(r.min_distance, 3); }},
      {"2r - 2 max m", [](const Run& r) { return fixed_decimals(r.distance_bound(), 3); }},
      {"min >= 2r - 2 max", [](const Run& r) { return yes_no(r.distance_ok()); }},
      {"max <= 5 cm", [](const Run& r) { return yes_no(r.max <= kTargetMax); }},
      {"min >= 2r - 0.02 m",
       [](const Run& r) { return yes_no(r.min_distance >= 2 * r.radius - kTargetCloseness); }},
      {"collisions", [](const Run& r) { return std::to_string(r.collisions); }},
      {"breaches r-r / r-obst",
       [](const Run& r) {
         return std::to_string(r.robot_breaches) + " / " + std::to_string(r.obstacle_breaches);
       }},
      {"min obstacle gap m",
       [](const Run& r) {
         return std::isfinite(r.min_obstacle_clearance)
                    ? fixed_decimals(r.min_obstacle_clearance, 3)
                    : std::string("-");
       }},
      {"goals",
       [](const Run& r) {
         return std::to_string(r.goals_reached) + "/" + std::to_string(r.robots);
       }},
      {"timeouts", [](const Run& r) { return std::to_string(r.command_timeouts); }},
      {"sim s / wall s",
       [](const Run& r) {
         return fixed_decimals(r.simulated_s, 1) + " / " + fixed_decimals(r.wall_s, 2);
       }},
  };
}

}  // namespace

std::vector<std::string> missed_targets(const std::vector<TrackingCase>& runs) {
  std::vector<std::string> missed;
  for (const TrackingCase& run : runs) {
    const std::string name = run.files.name + ": ";
    if (run.max > kTargetMax) missed.push_back(name + "max tracking error above 5 cm");
    if (run.min_distance < 2 * run.radius - kTargetCloseness)
      missed.push_back(name + "flown centres closer than 2r - 0.02 m");
    if (!run.distance_ok()) missed.push_back(name + "min distance below 2r - 2 max error");
    if (run.collisions > 0) missed.push_back(name + std::to_string(run.collisions) + " collisions");
    if (run.goals_reached < run.robots) missed.push_back(name + "not every goal reached");
  }
  return missed;
}

std::string tracking_markdown(const std::vector<TrackingCase>& runs,
                              const TrackingProvenance& provenance) {
  std::ostringstream out;
  out << "# LF tracking benchmark: agents and simulated fleet over DDS\n\n"
      << "Machine: " << provenance.machine << " | Date (UTC): " << provenance.date
      << " | Commit: " << provenance.commit << " | Command: `" << provenance.command << "`\n\n"
      << "Each run: `lf-plan` solves the instance; `lf-sim` (lock-step), one `lf-agent` process "
         "for the whole fleet and `lf-play-plan` (the server stand-in, plans from t0 = 1 s, "
         "dt = the instance's step_duration) run as separate processes on one DDS domain over "
         "loopback; motion capture at 100 Hz, control at 100 Hz, physics at 1 kHz. See "
         "docs/fleet-sim.md.\n\n"
      << "**Tracking error** e(t) = |p_true(t) - p_plan(t)|: the robot's true (simulated) centre "
         "against the plan's own curve, the quadratic B-spline of its waypoints (waypoint k due at "
         "t0 + k dt, at rest after the last), which the planner checked and the agents fly, in "
         "3-D for multirotors and in x, y for ground robots; sampled at every motion-capture tick "
         "(100 Hz) from t0 until 1 s after the last waypoint is due. RMS = sqrt(mean of e^2 over "
         "all robots and samples); max over the same "
         "samples. **Min distance**: the smallest true centre-to-centre distance between any two "
         "robots over the whole run, from lf-sim's collision monitor at every 1 ms physics step. "
         "The planner keeps the planned centres at least 2r apart at all times, so by the triangle "
         "inequality the flown ones stay at least 2r - 2 max error apart. **Breaches**: entries "
         "into the robots' envelopes, beside the collisions (centres below 2r - 0.1 m): a pair's "
         "centres closer than 2r, or a robot within r of an obstacle's surface (a negative "
         "**min obstacle gap**, robot surface to obstacle surface), each counted once per entry; "
         "so no collisions does not mean that the envelopes never touched.\n\n";
  out << render_markdown_table(columns(), runs) << '\n';
  const std::vector<std::string> missed = missed_targets(runs);
  out << "## Targets\n\n- Max tracking error at most 5 cm; flown centres never closer than "
         "2r - 0.02 m, nor than 2r - 2 max error; no collisions; every goal reached: "
      << (missed.empty() ? "**met** in every run" : "**NOT MET**") << "\n";
  for (const std::string& line : missed) out << "  - " << line << '\n';
  out << "\nThe plans are flyable (each kind's acceleration limit, docs/planner.md \"Plans a "
         "robot can fly\"), so the reference is the plan itself; `lf-bench-tracking` writes this "
         "file from lf-sim's summaries (`tracking.json` has the per-robot numbers).\n";
  return out.str();
}

nlohmann::json tracking_json(const std::vector<TrackingCase>& runs,
                             const TrackingProvenance& provenance) {
  nlohmann::json records = nlohmann::json::array();
  for (const TrackingCase& run : runs) {
    nlohmann::json tracking = run.summary["tracking"];
    tracking.erase("series");
    records.push_back({{"run", run.files.name},
                       {"instance", run.files.instance},
                       {"robots", run.robots},
                       {"kind", run.kind},
                       {"agent_radius_m", run.radius},
                       {"settings", run.summary["settings"]},
                       {"tracking", tracking},
                       {"min_robot_distance_m", run.min_distance},
                       {"distance_bound_m", run.distance_bound()},
                       {"distance_ok", run.distance_ok()},
                       {"min_obstacle_clearance_m", run.summary["min_obstacle_clearance_m"]},
                       {"collision_events", run.collisions},
                       {"envelope_breaches", run.summary["envelope_breaches"]},
                       {"goals_reached", run.goals_reached},
                       {"run_stats", run.summary["run"]}});
  }
  return {{"machine", provenance.machine},
          {"date_utc", provenance.date},
          {"commit", provenance.commit},
          {"command", provenance.command},
          {"runs", records},
          {"targets_met", missed_targets(runs).empty()}};
}

}  // namespace lf::bench
