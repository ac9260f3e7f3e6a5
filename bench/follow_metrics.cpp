#include "bench/follow_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <optional>

#include "bench/bench_report.hpp"
#include "bench/json_cells.hpp"
#include "clients/missiond/slot_assignment.hpp"

namespace lf::bench {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;
using Vec3 = Eigen::Vector3d;

// Horizontal: the formation is a circle in the plane, whatever the robots' heights.
Vec3 planar_point(const json& p) {
  return Vec3(p.at(0).get<double>(), p.at(1).get<double>(), 0);
}

ordered_json metres(const std::optional<double>& value) {
  return value ? ordered_json(std::round(*value * 1000) / 1000) : ordered_json();
}

ordered_json spread_json(const std::vector<double>& values) {
  return {{"p50", metres(percentile(values, 0.50))},
          {"p95", metres(percentile(values, 0.95))},
          {"max", metres(percentile(values, 1.0))}};
}

// Into `recording` itself (value() would return a copy that dies with the loop).
const json* target_of(const json& recording, const std::string& id) {
  if (!recording.contains("scripted_obstacles")) return nullptr;
  for (const json& obstacle : recording["scripted_obstacles"])
    if (obstacle.value("id", "") == id) return &obstacle;
  return nullptr;
}

struct Samples {
  std::vector<double> slot, radius;
  std::vector<std::vector<double>> per_robot;
  double min_gap = std::numeric_limits<double>::infinity();
};

// One recording sample k: every robot against its slot round the target there.
void add_sample(const json& paths, const Vec3& target, double target_radius, double agent_radius,
                const FollowSpec& spec, std::size_t k, Samples& samples) {
  std::vector<Vec3> robots;
  for (const json& path : paths) robots.push_back(planar_point(path["path"].at(k)));
  const std::vector<Vec3> slots =
      missions::circle_slots(target, spec.radius, static_cast<int>(robots.size()));
  const std::vector<int> slot_of = missions::assign_slots(robots, slots);
  for (std::size_t i = 0; i < robots.size(); ++i) {
    const double slot_error = (robots[i] - slots[static_cast<std::size_t>(slot_of[i])]).norm();
    const double distance = (robots[i] - target).norm();
    samples.slot.push_back(slot_error);
    samples.per_robot[i].push_back(slot_error);
    samples.radius.push_back(std::abs(distance - spec.radius));
    samples.min_gap = std::min(samples.min_gap, distance - target_radius - agent_radius);
  }
}

}  // namespace

ordered_json follow_metrics_json(const json& recording, const FollowSpec& spec) {
  ordered_json out = {{"target", spec.target},
                      {"radius_m", spec.radius},
                      {"from_sim_s", std::round(spec.from_sim_s * 10) / 10}};
  const json* target = target_of(recording, spec.target);
  const json& paths = recording.value("paths", json::array());
  const json& times = recording.value("times_ms", json::array());
  if (!target || paths.empty()) {
    out["error"] = "no scripted obstacle '" + spec.target + "' or no robots in the recording";
    return out;
  }
  const double target_radius = target->value("radius", 0.0);
  const double agent_radius = recording["instance"].value("agent_radius", 0.0);
  const json& positions = (*target)["positions"];
  Samples samples;
  samples.per_robot.resize(paths.size());
  for (std::size_t k = 0; k < times.size() && k < positions.size(); ++k) {
    if (times[k].get<double>() < spec.from_sim_s * 1000) continue;
    add_sample(paths, planar_point(positions[k]), target_radius, agent_radius, spec, k, samples);
  }
  out["samples"] = samples.per_robot.front().size();
  if (samples.slot.empty()) {
    out["error"] = "no samples after the settling time (a run too short?)";
    return out;
  }
  out["slot_error_m"] = spread_json(samples.slot);
  out["radius_error_m"] = spread_json(samples.radius);
  out["min_target_gap_m"] = metres(samples.min_gap);
  ordered_json robots = ordered_json::array();
  for (std::size_t i = 0; i < paths.size(); ++i) {
    ordered_json row = spread_json(samples.per_robot[i]);
    row["robot"] = paths[i].value("id", "");
    robots.push_back(std::move(row));
  }
  out["robots"] = std::move(robots);
  out["error"] = "";
  return out;
}

ordered_json follow_metrics_json(const std::string& recording_file, const FollowSpec& spec) {
  std::ifstream stream(recording_file);
  try {
    if (stream) return follow_metrics_json(json::parse(stream), spec);
  } catch (const json::exception& error) {
    return {{"target", spec.target}, {"error", recording_file + ": " + error.what()}};
  }
  return {{"target", spec.target}, {"error", "no recording " + recording_file}};
}

std::string follow_table(const std::vector<std::pair<std::string, json>>& reports) {
  using Row = std::pair<std::string, json>;
  std::vector<Row> rows;
  for (const Row& report : reports)
    if (report.second.contains("follow")) rows.push_back(report);
  if (rows.empty()) return "";
  const auto follow = [](const Row& r) -> const json& { return r.second["follow"]; };
  // The worst robot's p95: a formation is only as good as its laggard.
  const auto worst_p95 = [&](const Row& r) {
    double worst = -1;
    for (const json& robot : follow(r).value("robots", json::array()))
      if (robot["p95"].is_number()) worst = std::max(worst, robot["p95"].get<double>());
    return worst < 0 ? json() : json(worst);
  };
  const std::vector<TableColumn<Row>> columns = {
      {"run", [](const Row& r) { return r.first; }, true},
      {"target", [&](const Row& r) { return follow(r).value("target", std::string("-")); }, true},
      {"radius m", [&](const Row& r) { return cell(follow(r).value("radius_m", json()), 2); }},
      {"from s", [&](const Row& r) { return cell(follow(r).value("from_sim_s", json()), 0); }},
      {"slot error p50 / p95 / max cm",
       [&](const Row& r) {
         const json spread = follow(r).value("slot_error_m", json::object());
         return pair_cell(spread.value("p50", json()), spread.value("p95", json()), 1, 100) +
                " / " + cell(spread.value("max", json()), 1, 100);
       }},
      {"worst robot p95 cm", [&](const Row& r) { return cell(worst_p95(r), 1, 100); }},
      {"radius error p50 / p95 cm",
       [&](const Row& r) {
         const json spread = follow(r).value("radius_error_m", json::object());
         return pair_cell(spread.value("p50", json()), spread.value("p95", json()), 1, 100);
       }},
      {"min gap to target m",
       [&](const Row& r) { return cell(follow(r).value("min_target_gap_m", json()), 3); }},
      {"min gap robots m",
       [](const Row& r) { return cell(r.second["safety"].value("min_robot_gap_m", json()), 3); }},
      {"collisions", [](const Row& r) { return cell(r.second["safety"]["collision_events"], 0); }}};
  return render_markdown_table(columns, rows);
}

}  // namespace lf::bench
