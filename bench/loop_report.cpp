#include "bench/loop_report.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "bench/closed_loop.hpp"
#include "bench/markdown_table.hpp"

namespace lf::bench {
namespace {

constexpr std::size_t kEventsListed = 10;
constexpr std::size_t kCollisionsListedPerKind = 4;

// A command that runs the same configuration again (timing makes replans differ in detail).
std::string rerun_command(const LoopConfig& config) {
  return "lf-bench-loop --n " + std::to_string(config.robots) + " --rate-hz " +
         shortest_number(config.rate_hz) + " --cycles " + std::to_string(config.cycles) +
         " --pedestrians " + std::to_string(config.pedestrians) + " --seed " +
         std::to_string(config.seed) + " --mode " + mode_name(config.mode) + " --horizon-s " +
         shortest_number(config.prediction_horizon_s) +
         (config.executor == LoopExecutor::filtered ? " --executor filtered" : "");
}

bool filtered(const LoopSummary& summary) {
  return summary.executor == executor_name(LoopExecutor::filtered);
}

std::string bug_cell(int count) {
  return count == 0 ? "0" : "**" + std::to_string(count) + " (BUG)**";
}

std::string loud_cell(int count) {
  return count == 0 ? "0" : "**" + std::to_string(count) + "**";
}

std::string first_line(const std::string& text) {
  return text.substr(0, text.find('\n'));
}

using Columns = std::vector<TableColumn<LoopSummary>>;

Columns key_columns() {
  return {{"mode", [](const LoopSummary& s) { return s.mode; }, true},
          {"executor", [](const LoopSummary& s) { return s.executor; }, true},
          {"n", [](const LoopSummary& s) { return std::to_string(s.robots); }},
          {"Hz", [](const LoopSummary& s) { return shortest_number(s.rate_hz); }}};
}

Columns timing_columns() {
  Columns columns = key_columns();
  const Columns more = {
      {"cycles", [](const LoopSummary& s) { return std::to_string(s.cycles); }},
      {"solved", [](const LoopSummary& s) { return std::to_string(s.solved); }},
      {"partial", [](const LoopSummary& s) { return std::to_string(s.partial); }},
      {"failed", [](const LoopSummary& s) { return std::to_string(s.failed); }},
      {"deadline misses",
       [](const LoopSummary& s) {
         return std::to_string(s.deadline_misses) + " (" + fixed_decimals(s.miss_percent, 2) + "%)";
       }},
      {"replan p50 / p99 / max ms",
       [](const LoopSummary& s) {
         return fixed_or_dash(s.replan_p50_ms, 1) + " / " + fixed_or_dash(s.replan_p99_ms, 1) +
                " / " + fixed_or_dash(s.replan_max_ms, 1);
       }},
      {"overrun p50 / p99 / max ms",
       [](const LoopSummary& s) {
         return fixed_or_dash(s.overrun_p50_ms, 2) + " / " + fixed_or_dash(s.overrun_p99_ms, 2) +
                " / " + fixed_or_dash(s.overrun_max_ms, 2);
       }},
      {"reused", [](const LoopSummary& s) { return fixed_decimals(s.reuse_percent, 1) + "%"; }},
      {"repairs (replans)",
       [](const LoopSummary& s) {
         return std::to_string(s.repaired_robots) + " (" + std::to_string(s.replans_with_repair) +
                ")";
       }},
      {"pedestrian shrinks (replans)",
       [](const LoopSummary& s) { return std::to_string(s.shrunk_obstacles); }},
      {"invalid plans", [](const LoopSummary& s) { return bug_cell(s.invalid); }},
  };
  columns.insert(columns.end(), more.begin(), more.end());
  return columns;
}

// A smallest distance in metres; "-" when nothing was measured.
std::string metres_or_dash(double metres) {
  return std::isfinite(metres) ? fixed_decimals(metres, 3) : "-";
}

Columns execution_columns() {
  Columns columns = key_columns();
  const Columns more = {
      {"collisions r-r / r-obst / r-ped",
       [](const LoopSummary& s) {
         const sim::MonitorSummary& c = s.collisions;
         return loud_cell(c.robot_robot_collisions) + " / " +
                loud_cell(c.robot_obstacle_collisions) + " / " +
                loud_cell(c.robot_moving_collisions);
       }},
      {"breaches r-r / r-obst / r-ped",
       [](const LoopSummary& s) {
         const sim::MonitorSummary& c = s.collisions;
         return std::to_string(c.robot_robot_breaches) + " / " +
                std::to_string(c.robot_obstacle_breaches) + " / " +
                std::to_string(c.robot_moving_breaches);
       }},
      {"contacts",
       [](const LoopSummary& s) { return std::to_string(s.collisions.robot_moving_contacts); }},
      {"at fault",
       [](const LoopSummary& s) {
         return std::to_string(s.collisions.robot_moving_at_fault_contacts);
       }},
      {"min r-r distance m",
       [](const LoopSummary& s) { return metres_or_dash(s.collisions.min_robot_distance); }},
      {"min obst clearance m",
       [](const LoopSummary& s) { return metres_or_dash(s.collisions.min_obstacle_distance); }},
      {"min ped clearance m",
       [](const LoopSummary& s) { return metres_or_dash(s.collisions.min_moving_distance); }},
      {"goals", [](const LoopSummary& s) { return std::to_string(s.goals_reached); }},
      {"goals/min", [](const LoopSummary& s) { return fixed_decimals(s.goals_per_minute, 1); }},
      {"max wait (cycles)", [](const LoopSummary& s) { return std::to_string(s.max_goal_wait); }},
      {"starved", [](const LoopSummary& s) { return loud_cell(s.starved_robots); }},
  };
  columns.insert(columns.end(), more.begin(), more.end());
  return columns;
}

// Shares of the robots' sub-steps the filter changed, and how well they tracked the plan.
Columns filter_columns() {
  Columns columns = key_columns();
  const auto share = [](long long count, const LoopSummary& s) {
    const long long steps = s.filter_activity.steps;
    return fixed_decimals(steps > 0 ? 100.0 * static_cast<double>(count) / steps : 0, 2) + "%";
  };
  const Columns more = {
      {"robot sub-steps",
       [](const LoopSummary& s) { return std::to_string(s.filter_activity.steps); }},
      {"adjusted", [=](const LoopSummary& s) { return share(s.filter_activity.adjusted, s); }},
      {"own motion", [=](const LoopSummary& s) { return share(s.filter_activity.own_motion, s); }},
      {"braking", [=](const LoopSummary& s) { return share(s.filter_activity.braking, s); }},
      {"tracking RMS m",
       [](const LoopSummary& s) { return fixed_decimals(s.filter_activity.tracking_rms(), 3); }},
      {"max speed m/s",
       [](const LoopSummary& s) { return fixed_decimals(s.filter_activity.max_speed, 2); }},
  };
  columns.insert(columns.end(), more.begin(), more.end());
  return columns;
}

std::string met_line(const LoopSummary& summary) {
  return "**met** (" + std::to_string(summary.cycles) + " replans, " +
         fixed_decimals(100 - summary.miss_percent, 2) +
         "% within the deadline, every dispatched plan valid, " +
         (filtered(summary) ? "no robot-robot or robot-obstacle collision, no contact at fault"
                            : "no collision") +
         ", no robot starved)\n";
}

std::string target_lines(const std::vector<LoopSummary>& summaries) {
  std::string lines;
  for (const LoopSummary& summary : summaries) {
    const auto target = target_for(summary);
    if (!target) continue;
    const std::vector<std::string> shortfalls = target_shortfalls(summary, *target);
    lines += "- " + summary.label + ": ";
    if (shortfalls.empty()) {
      lines += met_line(summary);
      continue;
    }
    lines += "**NOT MET**: ";
    for (std::size_t i = 0; i < shortfalls.size(); ++i) lines += (i ? ", " : "") + shortfalls[i];
    lines += "\n";
  }
  return lines.empty() ? "- (no full-mode run of a target configuration)\n" : lines;
}

// Goals per minute of each mode, one row per (n, rate).
std::string comparison_table(const std::vector<LoopSummary>& summaries) {
  struct Row {
    int robots;
    double rate_hz;
    std::vector<std::optional<double>> per_mode;  // full, no-reuse, no-refine
  };
  const std::vector<LoopMode> modes = {LoopMode::full, LoopMode::no_reuse, LoopMode::no_refine};
  std::vector<Row> rows;
  for (const LoopSummary& s : summaries) {
    auto row = std::find_if(rows.begin(), rows.end(), [&](const Row& r) {
      return r.robots == s.robots && r.rate_hz == s.rate_hz;
    });
    if (row == rows.end()) row = rows.insert(rows.end(), {s.robots, s.rate_hz, {{}, {}, {}}});
    for (std::size_t m = 0; m < modes.size(); ++m)
      if (s.mode == mode_name(modes[m])) row->per_mode[m] = s.goals_per_minute;
  }
  std::vector<TableColumn<Row>> columns = {
      {"n", [](const Row& r) { return std::to_string(r.robots); }},
      {"Hz", [](const Row& r) { return shortest_number(r.rate_hz); }}};
  for (std::size_t m = 0; m < modes.size(); ++m)
    columns.push_back({std::string(mode_name(modes[m])) + " goals/min",
                       [m](const Row& r) { return fixed_or_dash(r.per_mode[m], 1); }});
  return render_markdown_table(columns, rows);
}

std::string invalid_plan_lines(const LoopRun& run, const LoopSummary& summary) {
  std::string lines;
  for (std::size_t i = 0; i < run.invalid_plans.size() && i < kEventsListed; ++i)
    lines += "- **INVALID PLAN (planner bug)**: " + summary.label + ", cycle " +
             std::to_string(run.invalid_plans[i].cycle) + ": " +
             first_line(run.invalid_plans[i].what) + "\n";
  if (run.invalid_plans.size() > kEventsListed)
    lines += "- ... and " + std::to_string(run.invalid_plans.size() - kEventsListed) +
             " more invalid plans in this run (all are in the JSON)\n";
  return lines;
}

// The tick whose move (or sub-steps) the collision began in: ticks are one period apart.
int onset_tick(const sim::CollisionEvent& e, const LoopConfig& config) {
  return static_cast<int>(std::ceil(fleet::seconds(e.onset) / config.period_s() - 1e-6));
}

// Whether the commanded (reference) move kept the plan's own clearance: the threshold plus the
// slack that absorbs tracking error.
bool commanded_clear(const sim::CollisionEvent& e, const sim::CollisionThresholds& thresholds) {
  const double slack = e.kind == sim::CollisionKind::robot_robot ? thresholds.robot_robot_slack
                       : e.kind == sim::CollisionKind::robot_obstacle
                           ? thresholds.obstacle_slack
                           : thresholds.moving_obstacle_slack;
  return e.commanded_distance && *e.commanded_distance >= e.threshold + slack - 1e-6;
}

std::string collision_line(const sim::CollisionEvent& e, const LoopRun& run,
                           const LoopSummary& summary) {
  const bool clear = commanded_clear(e, run.config.collision);
  return "- **COLLISION** " + summary.label + ", tick " +
         std::to_string(onset_tick(e, run.config)) + ": " + sim::to_string(e.kind) + " " + e.robot +
         " / " + e.other + " at " + fixed_decimals(e.distance_at_onset, 3) + " m" +
         (e.commanded_distance ? " (commanded " + fixed_decimals(*e.commanded_distance, 3) + " m)"
                               : "") +
         (filtered(summary)
              ? (clear ? "; the plan's reference kept its clearance: the dynamics"
                       : "; the plan's reference itself was too close")
              : (clear ? "; the commanded move kept the plan's clearance: tracking noise"
                       : "; the commanded move itself was too close")) +
         "\n";
}

// The first few collisions of each kind.
std::string collision_lines(const LoopRun& run, const LoopSummary& summary) {
  std::string lines;
  for (const sim::CollisionKind kind :
       {sim::CollisionKind::robot_robot, sim::CollisionKind::robot_obstacle,
        sim::CollisionKind::robot_moving_obstacle}) {
    std::size_t listed = 0;
    for (const sim::CollisionEvent& e : run.collision_events)
      if (e.kind == kind && listed++ < kCollisionsListedPerKind)
        lines += collision_line(e, run, summary);
  }
  return lines;
}

// The first failure of each status, e.g. "first timeout: cycle 3".
std::string first_failures(const LoopRun& run) {
  std::string text;
  for (const char* status : {"timeout", "invalid"}) {
    const auto found =
        std::find_if(run.failures.begin(), run.failures.end(),
                     [&](const PlanEvent& f) { return f.what.rfind(status, 0) == 0; });
    if (found == run.failures.end()) continue;
    text += std::string(text.empty() ? "" : "; ") + "first " + status + ": cycle " +
            std::to_string(found->cycle) +
            (found->what == status ? "" : " (" + first_line(found->what) + ")");
  }
  return text;
}

std::string failure_lines(const LoopRun& run, const LoopSummary& summary) {
  if (run.failures.empty()) return {};
  return "- " + summary.label + ": " + std::to_string(summary.failed) + " failed replans (" +
         std::to_string(run.failures_timeout) + " timeout, " +
         std::to_string(run.failures_invalid) + " invalid); " + first_failures(run) + "\n";
}

nlohmann::json optional_json(const std::optional<double>& value) {
  return value ? nlohmann::json(*value) : nlohmann::json(nullptr);
}

nlohmann::json finite_json(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json filter_json(const FilterActivity& f) {
  return {{"robot_substeps", f.steps},          {"adjusted", f.adjusted},
          {"own_motion", f.own_motion},         {"braking", f.braking},
          {"tracking_rms_m", f.tracking_rms()}, {"max_speed_m_s", f.max_speed}};
}

nlohmann::json summary_json(const LoopSummary& s) {
  const auto target = target_for(s);
  nlohmann::json json = {
      {"mode", s.mode},
      {"executor", s.executor},
      {"n", s.robots},
      {"rate_hz", s.rate_hz},
      {"period_ms", s.period_ms},
      {"limit_ms", s.limit_ms},
      {"pedestrians", s.pedestrians},
      {"cycles", s.cycles},
      {"solved", s.solved},
      {"partial", s.partial},
      {"replans_shrinking_pedestrians", s.shrunk_obstacles},
      {"failed", s.failed},
      {"invalid_plans", s.invalid},
      {"deadline_misses", s.deadline_misses},
      {"deadline_miss_percent", s.miss_percent},
      {"replan_ms",
       {{"p50", optional_json(s.replan_p50_ms)},
        {"p99", optional_json(s.replan_p99_ms)},
        {"max", optional_json(s.replan_max_ms)}}},
      {"overrun_ms",
       {{"p50", optional_json(s.overrun_p50_ms)},
        {"p99", optional_json(s.overrun_p99_ms)},
        {"max", optional_json(s.overrun_max_ms)}}},
      {"reuse_percent", s.reuse_percent},
      {"repaired_robots", s.repaired_robots},
      {"replans_with_repair", s.replans_with_repair},
      {"collisions",
       {{"robot_robot", s.collisions.robot_robot_collisions},
        {"robot_obstacle", s.collisions.robot_obstacle_collisions},
        {"robot_pedestrian", s.collisions.robot_moving_collisions}}},
      {"envelope_breaches",
       {{"robot_robot", s.collisions.robot_robot_breaches},
        {"robot_obstacle", s.collisions.robot_obstacle_breaches},
        {"robot_pedestrian", s.collisions.robot_moving_breaches}}},
      {"pedestrian_contacts",
       {{"contacts", s.collisions.robot_moving_contacts},
        {"at_fault", s.collisions.robot_moving_at_fault_contacts}}},
      {"min_robot_distance_m", finite_json(s.collisions.min_robot_distance)},
      {"min_obstacle_clearance_m", finite_json(s.collisions.min_obstacle_distance)},
      {"min_pedestrian_clearance_m", finite_json(s.collisions.min_moving_distance)},
      {"goals_reached", s.goals_reached},
      {"simulated_minutes", s.simulated_minutes},
      {"goals_per_minute", s.goals_per_minute},
      {"max_goal_wait_cycles", s.max_goal_wait},
      {"starved_robots", s.starved_robots},
      {"max_start_shift_m", s.max_start_shift},
      {"setup_error", s.setup_error}};
  if (target) json["target_shortfalls"] = target_shortfalls(s, *target);
  if (filtered(s)) json["safety_filter"] = filter_json(s.filter_activity);
  return json;
}

nlohmann::json filtered_options_json(const LoopConfig& c) {
  const FilteredExecutorOptions& f = c.filtered;
  const bool planar = !(c.arena.size.z() > 0);
  return {{"substep_rate_hz", f.substep_rate_hz},
          {"max_speed_m_s", tracking_speed_limit(f, planar, c.arena.agent_radius)},
          {"position_gain", f.position_gain},
          {"velocity_gain", f.velocity_gain},
          {"response_lag_s", f.response_lag},
          {"disturbance_correlation_s", f.disturbance_correlation}};
}

nlohmann::json config_json(const LoopConfig& c) {
  return {{"n", c.robots},
          {"rate_hz", c.rate_hz},
          {"cycles", c.cycles},
          {"pedestrians", c.pedestrians},
          {"seed", c.seed},
          {"mode", mode_name(c.mode)},
          {"tracking_sigma_m", c.noise.sigma},
          {"noise_clip_sigmas", c.noise.clip_sigmas},
          {"goal_tolerance_m", c.goal_tolerance_factor * c.arena.target_radius},
          {"starvation_bound_cycles", c.starvation_bound},
          {"deadline_slack_ms", c.deadline_slack_ms},
          {"prediction_horizon_s", c.prediction_horizon_s},
          {"reuse_threshold_m", c.mode == LoopMode::no_reuse ? -1 : c.reuse_threshold},
          {"anytime", c.mode != LoopMode::no_refine},
          {"executor", executor_name(c.executor)},
          {"filtered", c.executor == LoopExecutor::filtered ? filtered_options_json(c)
                                                            : nlohmann::json(nullptr)}};
}

// Per-cycle samples as one array per field: compact, and easy to plot.
nlohmann::json cycles_json(const std::vector<CycleSample>& cycles) {
  nlohmann::json replan = nlohmann::json::array(), planner = nlohmann::json::array(),
                 status = nlohmann::json::array(), dispatched = nlohmann::json::array(),
                 reused = nlohmann::json::array(), repaired = nlohmann::json::array(),
                 iterations = nlohmann::json::array(), goals = nlohmann::json::array();
  const auto rounded = [](double ms) { return std::round(ms * 1000) / 1000; };
  for (const CycleSample& c : cycles) {
    replan.push_back(rounded(c.replan_ms));
    planner.push_back(rounded(c.planner_ms));
    status.push_back(planner::to_string(c.status));
    dispatched.push_back(c.dispatched);
    reused.push_back(c.reused);
    repaired.push_back(c.repaired);
    iterations.push_back(c.refine_iterations);
    goals.push_back(c.goals_reached);
  }
  return {{"replan_ms", replan},
          {"planner_elapsed_ms", planner},
          {"status", status},
          {"dispatched", dispatched},
          {"reused", reused},
          {"repaired_robots", repaired},
          {"refine_iterations", iterations},
          {"goals_reached_cumulative", goals}};
}

nlohmann::json events_json(const std::vector<PlanEvent>& events) {
  nlohmann::json json = nlohmann::json::array();
  for (const PlanEvent& e : events) json.push_back({{"cycle", e.cycle}, {"what", e.what}});
  return json;
}

nlohmann::json collisions_json(const LoopRun& run) {
  nlohmann::json events = nlohmann::json::array();
  for (const sim::CollisionEvent& e : run.collision_events)
    events.push_back(
        {{"tick", onset_tick(e, run.config)},
         {"kind", sim::to_string(e.kind)},
         {"robot", e.robot},
         {"other", e.other},
         {"distance_m", e.distance_at_onset},
         {"min_distance_m", e.min_distance},
         {"threshold_m", e.threshold},
         {"commanded_distance_m",
          e.commanded_distance ? nlohmann::json(*e.commanded_distance) : nlohmann::json(nullptr)},
         {"commanded_clear", commanded_clear(e, run.config.collision)}});
  return events;
}

nlohmann::json run_json(const LoopRun& run, const LoopSummary& summary) {
  return {{"config", config_json(run.config)},
          {"arena_seed", run.arena_seed},
          {"summary", summary_json(summary)},
          {"invalid_plans", events_json(run.invalid_plans)},
          {"failures_first", events_json(run.failures)},
          {"failures_timeout", run.failures_timeout},
          {"failures_invalid", run.failures_invalid},
          {"collision_events_first", collisions_json(run)},
          {"goal_sampling_failures", run.goal_sampling_failures},
          {"unreachable_goal_candidates", run.unreachable_goal_candidates},
          {"longest_goal_wait_per_robot_cycles", run.longest_wait_per_robot},
          {"cycles", cycles_json(run.cycles)}};
}

// The executor's part of the settings line.
std::string executor_settings(const LoopConfig& c) {
  std::ostringstream text;
  if (c.executor == LoopExecutor::kinematic) {
    text << "tracking noise sigma " << 100 * c.noise.sigma << " cm per axis, clipped at "
         << c.noise.clip_sigmas << " sigma";
    return text.str();
  }
  const FilteredExecutorOptions& f = c.filtered;
  const bool planar = !(c.arena.size.z() > 0);
  text << "filtered executor: double integrators at " << f.substep_rate_hz << " Hz, PD gains "
       << f.position_gain << " / " << f.velocity_gain << ", speed limit "
       << fixed_decimals(tracking_speed_limit(f, planar, c.arena.agent_radius), 2)
       << " m/s, response lag " << f.response_lag << " s, the control agents' safety filter ("
       << (planar ? "ground" : "multirotor") << " options), disturbance sigma "
       << f.position_gain * c.noise.sigma << " m/s^2 per axis (Gauss-Markov, "
       << f.disturbance_correlation << " s), clipped at " << c.noise.clip_sigmas << " sigma";
  return text.str();
}

}  // namespace

std::string loop_problem_report(const std::vector<LoopRun>& runs,
                                const std::vector<LoopSummary>& summaries) {
  std::string report;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!summaries[i].setup_error.empty())
      report += "- **SETUP FAILED** " + summaries[i].label + ": " + summaries[i].setup_error + "\n";
    report += invalid_plan_lines(runs[i], summaries[i]);
    report += collision_lines(runs[i], summaries[i]);
    if (!runs[i].invalid_plans.empty() || runs[i].collisions.collisions() > 0)
      report += "  reproduce with `" + rerun_command(runs[i].config) +
                "` (same arena, noise and pedestrians; replans depend on timing)\n";
  }
  return report;
}

std::string loop_markdown_report(const std::vector<LoopRun>& runs,
                                 const std::vector<LoopSummary>& summaries) {
  std::string report = "## Targets\n\n" + target_lines(summaries);
  report += "\n## Replanning\n\n" + render_markdown_table(timing_columns(), summaries);
  report +=
      "\n## Execution (ground truth)\n\n" + render_markdown_table(execution_columns(), summaries);
  std::vector<LoopSummary> filtered_runs;
  std::copy_if(summaries.begin(), summaries.end(), std::back_inserter(filtered_runs), filtered);
  if (!filtered_runs.empty())
    report += "\n## Safety filter (filtered executor)\n\n" +
              render_markdown_table(filter_columns(), filtered_runs);
  report += "\n## Goals per minute by mode\n\n" + comparison_table(summaries);
  std::string failures;
  for (std::size_t i = 0; i < runs.size(); ++i) failures += failure_lines(runs[i], summaries[i]);
  if (!failures.empty()) report += "\n## Failed replans\n\n" + failures;
  if (const std::string problems = loop_problem_report(runs, summaries); !problems.empty())
    report += "\n## PROBLEMS FOUND\n\n" + problems;
  return report;
}

std::string loop_markdown_document(const Provenance& provenance, const std::string& report,
                                   const std::vector<LoopRun>& runs) {
  std::ostringstream settings;
  if (!runs.empty()) {
    const LoopConfig& c = runs.front().config;
    const ArenaSpec& a = c.arena;
    settings << "Arena " << a.size.x() << "x" << a.size.y() << "x" << a.size.z() << " m, "
             << a.poles << " poles r=" << a.pole_radius << " m (seed " << c.seed << ", arena seed "
             << runs.front().arena_seed << "); robots r=" << a.agent_radius
             << ", r_t=" << a.target_radius << ", d=" << a.travel_distance << " m; "
             << c.pedestrians
             << " pedestrians (lf-sim's random pedestrians: r=" << c.pedestrian.radius << " m, "
             << c.pedestrian.speed << " m/s, turning at " << c.pedestrian.max_acceleration
             << " m/s^2; radius_growth " << c.pedestrian_radius_growth << " m/s, predicted "
             << c.prediction_horizon_s << " s ahead, told to the planner "
             << 100 * c.pedestrian_margin << " cm larger as room for tracking noise); "
             << executor_settings(c) << "; a goal is reached within " << c.goal_tolerance_factor
             << " r_t; a replan misses its deadline when it takes "
             << "longer than the period + " << c.deadline_slack_ms
             << " ms; collision: robots closer than 2r - " << c.collision.robot_robot_slack
             << " m, or closer than r - " << c.collision.obstacle_slack
             << " m to an obstacle or r - " << c.collision.moving_obstacle_slack
             << " m to a pedestrian (lf-sim's monitor, one per onset).\n\n";
  }
  return "# LF closed-loop benchmark\n\nMachine: " + provenance.machine +
         " | Date (UTC): " + provenance.date + " | Commit: " + provenance.commit + " | Command: `" +
         provenance.command + "` | Load average (1 min) before / after: " + provenance.load_before +
         " / " + provenance.load_after + "\n\n" + settings.str() + report +
         "\nSee bench/README.md (lf-bench-loop) for the columns.\n";
}

std::string loop_results_json(const Provenance& provenance, const std::vector<LoopRun>& runs,
                              const std::vector<LoopSummary>& summaries) {
  nlohmann::json document = {{"machine", provenance.machine},
                             {"date_utc", provenance.date},
                             {"commit", provenance.commit},
                             {"command", provenance.command},
                             {"load_average_before", provenance.load_before},
                             {"load_average_after", provenance.load_after}};
  document["runs"] = nlohmann::json::array();
  for (std::size_t i = 0; i < runs.size(); ++i)
    document["runs"].push_back(run_json(runs[i], summaries[i]));
  return document.dump(1) + "\n";
}

}  // namespace lf::bench
