#include "sim_fleet/tools/sim_summary.hpp"

#include <cmath>
#include <sstream>

#include "sim_fleet/collision_report.hpp"

namespace lf::sim {
namespace {

using nlohmann::json;

json rounded_or_null(double value) {
  return std::isfinite(value) ? json(std::round(value * 1e6) / 1e6) : json(nullptr);
}

json settings_json(const SimNodeOptions& options) {
  const MotionCaptureParams& capture = options.motion_capture;
  return {{"pose_rate_hz", capture.rate_hz},
          {"pose_noise_m", capture.position_std},
          {"orientation_noise_rad", capture.orientation_std},
          {"latency_ms", fleet::seconds(capture.latency) * 1e3},
          {"pose_loss", options.pose_loss},
          {"wind_mps", {options.wind.mean.x(), options.wind.mean.y(), options.wind.mean.z()}},
          {"gust_std_mps", options.wind.gust_std},
          {"mass_mismatch", options.mass_mismatch},
          {"seed", options.seed}};
}

// A plan ends within target_radius of the goal (lf-plan's contract), and a robot at rest is
// within a few centimetres of its plan's end: reached within target_radius + this.
constexpr double kGoalTolerance = 0.05;  // m

json goals_json(const FleetSimulator& simulator) {
  const scenario::Scenario& instance = simulator.config().environment;
  json robots = json::array();
  int reached = 0;
  for (const scenario::Scenario::Agent& agent : instance.agents) {
    const std::optional<TrueState> state = simulator.true_state(agent.id);
    if (!state) continue;
    Eigen::Vector3d offset = state->position - agent.goal;
    if (state->kind == fleet::RobotKind::ground) offset.z() = 0;
    const bool at_goal = offset.norm() <= instance.target_radius + kGoalTolerance;
    reached += at_goal ? 1 : 0;
    const Eigen::Vector3d& p = state->position;
    robots.push_back({{"id", agent.id},
                      {"final_position",
                       {rounded_or_null(p.x()), rounded_or_null(p.y()), rounded_or_null(p.z())}},
                      {"final_distance_m", rounded_or_null(offset.norm())},
                      {"reached", at_goal}});
  }
  return {{"target_radius_m", instance.target_radius},
          {"tolerance_m", kGoalTolerance},
          {"reached", reached},
          {"robots", robots}};
}

json run_json(const SimRunStats& stats, double simulated_s, bool lockstep) {
  const double running_s = stats.wall_s - stats.startup_wall_s;
  return {{"ticks", stats.ticks},
          {"poses", stats.poses},
          {"poses_dropped", stats.poses_dropped},
          {"retransmissions", stats.retransmissions},
          {"commands_applied", stats.commands_applied},
          {"commands_refused", stats.commands_refused},
          {"command_timeouts", stats.command_timeouts},
          {"timed_out_robots", stats.timed_out_robots},
          {"startup_wall_s", rounded_or_null(stats.startup_wall_s)},
          {"wall_s", rounded_or_null(stats.wall_s)},
          {"realtime_factor",
           lockstep && running_s > 0 ? rounded_or_null(simulated_s / running_s) : json(1.0)},
          {"stopped_by_signal", stats.stopped_by_signal}};
}

const char* shape_name(MovingShapeKind kind) {
  return kind == MovingShapeKind::sphere ? "sphere" : "cylinder";
}

// Each pedestrian and how close it came to a robot (surface to surface).
json pedestrians_json(const FleetSimulator& simulator) {
  const std::vector<ScriptedObstacleSpec>& specs = simulator.config().scripted_obstacles;
  const std::vector<MovingApproach>& approaches = simulator.monitor().moving_approaches();
  json pedestrians = json::array();
  for (std::size_t i = 0; i < specs.size() && i < approaches.size(); ++i) {
    const MovingApproach& approach = approaches[i];
    const bool met = !approach.robot.empty();
    pedestrians.push_back({{"id", specs[i].id},
                           {"shape", shape_name(specs[i].kind)},
                           {"radius_m", specs[i].radius},
                           {"speed_mps", specs[i].speed},
                           {"max_acceleration_mps2", specs[i].max_acceleration},
                           {"waypoints", specs[i].waypoints.size()},
                           {"min_robot_gap_m", rounded_or_null(approach.min_gap)},
                           {"closest_robot", met ? json(approach.robot) : json(nullptr)},
                           {"closest_at_s", met ? rounded_or_null(fleet::seconds(
                                                      approach.at - simulator.config().start_time))
                                                : json(nullptr)}});
  }
  return pedestrians;
}

// Beside the collisions: entries into the robots' envelopes, which touch at a gap of 0.
json breaches_json(const MonitorSummary& monitor) {
  return {{"robot_robot", monitor.robot_robot_breaches},
          {"robot_obstacle", monitor.robot_obstacle_breaches},
          {"robot_pedestrian", monitor.robot_moving_breaches},
          {"total", monitor.breaches()}};
}

// Robot-pedestrian contacts (the robot_pedestrian breaches) and those the robot is at fault for.
json pedestrian_contacts_json(const CollisionMonitor& monitor) {
  return {{"contacts", monitor.summary().robot_moving_contacts},
          {"at_fault", monitor.summary().robot_moving_at_fault_contacts},
          {"at_fault_approach_speed_mps", monitor.thresholds().at_fault_approach_speed}};
}

json obstacle_reports_json(const ReportCounts& counts, const SimNodeOptions& options) {
  return {{"target", options.report->name()},
          {"rate_hz", options.report->rate_hz},
          {"ttl_ms", options.perception.ttl_ms},
          {"position_noise_m", options.perception.position_noise_m},
          {"sent", counts.sent},
          {"failed", counts.failed},
          {"superseded", counts.superseded},
          {"last_error", counts.last_error.empty() ? json(nullptr) : json(counts.last_error)}};
}

}  // namespace

json summary_json(const FleetSimulator& simulator, const TrackingMonitor& tracking,
                  const AgentStatusBoard& agents, const SimRunStats& stats,
                  const SimNodeOptions& options) {
  const MonitorSummary& monitor = simulator.summary();
  const double simulated_s = fleet::seconds(simulator.now() - simulator.config().start_time);
  json summary = {{"mode", options.lockstep ? "lockstep" : "realtime"},
                  {"instance", options.instance_file},
                  {"robots", simulator.config().robots.size()},
                  {"agent_radius_m", options.instance.agent_radius},
                  {"simulated_s", rounded_or_null(simulated_s)},
                  {"settings", settings_json(options)},
                  {"run", run_json(stats, simulated_s, options.lockstep)},
                  {"min_robot_distance_m", rounded_or_null(monitor.min_robot_distance)},
                  {"min_robot_gap_m", rounded_or_null(monitor.min_robot_gap)},
                  {"min_obstacle_distance_m", rounded_or_null(monitor.min_obstacle_distance)},
                  {"min_obstacle_clearance_m", rounded_or_null(monitor.min_obstacle_gap)},
                  {"min_pedestrian_gap_m", rounded_or_null(monitor.min_moving_gap)},
                  {"pedestrians", pedestrians_json(simulator)},
                  {"collision_events", monitor.collisions()},
                  {"envelope_breaches", breaches_json(monitor)},
                  {"pedestrian_contacts", pedestrian_contacts_json(simulator.monitor())},
                  {"collisions", collision_report_json(simulator.monitor())},
                  {"tracking", tracking.to_json()},
                  {"goals", goals_json(simulator)},
                  {"agents", agents.to_json()}};
  if (stats.obstacle_reports && options.report) {
    summary["obstacle_reports"] = obstacle_reports_json(*stats.obstacle_reports, options);
  }
  return summary;
}

std::string summary_markdown(const json& summary) {
  const auto cell = [](const json& value) {
    return value.is_null() ? std::string("-") : value.dump();
  };
  const json& run = summary["run"];
  const json& tracking = summary["tracking"];
  const json& breaches = summary["envelope_breaches"];
  // A summary from before lf-sim counted contacts has none: "-".
  const json contacts = summary.value("pedestrian_contacts", json::object());
  std::ostringstream out;
  out << "| quantity | value |\n|---|---:|\n"
      << "| mode | " << summary["mode"].get<std::string>() << " |\n"
      << "| robots | " << summary["robots"] << " |\n"
      << "| simulated s | " << cell(summary["simulated_s"]) << " |\n"
      << "| wall s | " << cell(run["wall_s"]) << " |\n"
      << "| real-time factor | " << cell(run["realtime_factor"]) << " |\n"
      << "| poses published / dropped | " << run["poses"] << " / "
      << cell(run.value("poses_dropped", json())) << " |\n"
      << "| command timeouts | " << run["command_timeouts"] << " |\n"
      << "| min robot-robot distance m | " << cell(summary["min_robot_distance_m"]) << " |\n"
      << "| min obstacle clearance m | " << cell(summary["min_obstacle_clearance_m"]) << " |\n"
      << "| collision events | " << summary["collision_events"] << " |\n"
      << "| envelope breaches r-r / r-obst / r-ped | " << breaches["robot_robot"] << " / "
      << breaches["robot_obstacle"] << " / " << breaches["robot_pedestrian"] << " |\n"
      << "| pedestrian contacts / at fault | " << cell(contacts.value("contacts", json())) << " / "
      << cell(contacts.value("at_fault", json())) << " |\n"
      << "| RMS tracking error m | " << cell(tracking["rms_m"]) << " |\n"
      << "| max tracking error m | " << cell(tracking["max_m"]) << " |\n"
      << "| p50 / p95 tracking error m | " << cell(tracking["p50_m"]) << " / "
      << cell(tracking["p95_m"]) << " |\n"
      << "| goals reached | " << summary["goals"]["reached"] << " / " << summary["robots"]
      << " |\n";
  if (summary.contains("pedestrians") && !summary["pedestrians"].empty()) {
    out << "| pedestrians | " << summary["pedestrians"].size() << " |\n"
        << "| min pedestrian-robot gap m | " << cell(summary["min_pedestrian_gap_m"]) << " |\n";
  }
  if (summary.contains("obstacle_reports")) {
    const json& reports = summary["obstacle_reports"];
    out << "| obstacle reports sent / failed | " << reports["sent"] << " / " << reports["failed"]
        << " |\n";
  }
  return out.str();
}

}  // namespace lf::sim
