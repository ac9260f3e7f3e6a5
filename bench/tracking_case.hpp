// One run of the tracking benchmark: the instance, the lf-plan solution, and lf-sim's summary and
// recording of the fleet flying it over DDS; the numbers the report and plot are made of.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "planner/instance.hpp"
#include "planner/io/instance_json.hpp"

namespace lf::bench {

struct TrackingCaseFiles {
  std::string name;
  std::string instance;
  std::string solution;
  std::string summary;    // lf-sim --summary-out
  std::string recording;  // lf-sim --record
};

struct TrackingCase {
  TrackingCaseFiles files;
  planner::Instance instance;
  planner::Solution solution;
  nlohmann::json summary;
  nlohmann::json recording;

  std::string kind;  // "multirotor" or "ground"
  int robots = 0;
  double radius = 0;
  double rms = 0;           // RMS tracking error, m (lf-sim's definition)
  double max = 0;           // max tracking error, m
  double min_distance = 0;  // ground-truth minimum centre distance between robots, m
  int collisions = 0;
  // Envelope breaches (lf-sim's envelope_breaches): entries of robot pairs closer than 2r, and of
  // robots within r of a static obstacle.
  int robot_breaches = 0;
  int obstacle_breaches = 0;
  // Robot surface to obstacle surface, m (negative: a breach; infinite: no obstacles).
  double min_obstacle_clearance = 0;
  int goals_reached = 0;
  int command_timeouts = 0;
  double simulated_s = 0;
  double wall_s = 0;

  // The planned paths keep centres 2r apart at all times, so the flown ones keep at least this.
  double distance_bound() const { return 2 * radius - 2 * max; }
  bool distance_ok() const { return min_distance >= distance_bound(); }
};

// "NAME=INSTANCE,SOLUTION,SUMMARY,RECORDING"; throws std::invalid_argument.
TrackingCaseFiles parse_case_files(const std::string& text);

// Reads and checks the four files; throws std::runtime_error naming the file and field.
TrackingCase load_tracking_case(const TrackingCaseFiles& files);

}  // namespace lf::bench
