#include "bench/tracking_case.hpp"

#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>

namespace lf::bench {
namespace {

// lf-sim gives no obstacle clearance (null) when the instance has no obstacles.
constexpr double kNoObstacles = std::numeric_limits<double>::infinity();

nlohmann::json read_json(const std::string& file) {
  std::ifstream stream(file);
  if (!stream) throw std::runtime_error(std::string("cannot read '").append(file).append("'"));
  std::ostringstream text;
  text << stream.rdbuf();
  try {
    return nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(std::string(file).append(": malformed JSON: ").append(error.what()));
  }
}

// The number at `path` ("tracking/rms_m"), or an error naming the file and field.
double number_at(const nlohmann::json& document, const std::string& file, const std::string& path) {
  const nlohmann::json::json_pointer pointer(std::string("/").append(path));
  if (!document.contains(pointer) || !document.at(pointer).is_number()) {
    throw std::runtime_error(
        std::string(file).append(": ").append(path).append(": missing or not a number"));
  }
  return document.at(pointer).get<double>();
}

}  // namespace

TrackingCaseFiles parse_case_files(const std::string& text) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0) {
    throw std::invalid_argument("expected NAME=INSTANCE,SOLUTION,SUMMARY,RECORDING");
  }
  std::vector<std::string> parts;
  std::stringstream rest(text.substr(equals + 1));
  for (std::string part; std::getline(rest, part, ',');) parts.push_back(part);
  if (parts.size() != 4) throw std::invalid_argument("expected four files after NAME=");
  return {text.substr(0, equals), parts[0], parts[1], parts[2], parts[3]};
}

TrackingCase load_tracking_case(const TrackingCaseFiles& files) {
  TrackingCase run;
  run.files = files;
  run.instance = planner::read_instance_file(files.instance);
  run.solution = planner::read_solution_file(files.solution);
  run.summary = read_json(files.summary);
  run.recording = read_json(files.recording);
  const nlohmann::json& s = run.summary;
  const std::string& f = files.summary;
  run.kind = run.instance.workspace.planar() ? "ground" : "multirotor";
  run.robots = static_cast<int>(number_at(s, f, "robots"));
  run.radius = number_at(s, f, "agent_radius_m");
  run.rms = number_at(s, f, "tracking/rms_m");
  run.max = number_at(s, f, "tracking/max_m");
  run.min_distance = number_at(s, f, "min_robot_distance_m");
  run.collisions = static_cast<int>(number_at(s, f, "collision_events"));
  run.robot_breaches = static_cast<int>(number_at(s, f, "envelope_breaches/robot_robot"));
  run.obstacle_breaches = static_cast<int>(number_at(s, f, "envelope_breaches/robot_obstacle"));
  const nlohmann::json& clearance = s.value("min_obstacle_clearance_m", nlohmann::json());
  run.min_obstacle_clearance = clearance.is_number() ? clearance.get<double>() : kNoObstacles;
  run.goals_reached = static_cast<int>(number_at(s, f, "goals/reached"));
  run.command_timeouts = static_cast<int>(number_at(s, f, "run/command_timeouts"));
  run.simulated_s = number_at(s, f, "simulated_s");
  run.wall_s = number_at(s, f, "run/wall_s");
  if (!run.solution.solved) throw std::runtime_error(files.solution + ": unsolved");
  if (!run.recording.contains("paths") || !run.recording["paths"].is_array()) {
    throw std::runtime_error(files.recording + ": paths: missing");
  }
  return run;
}

}  // namespace lf::bench
