// Ground-truth tracking error of the simulated fleet against the plans heard on lf/plan:
// e(t) = |p_true(t) - p_plan(t)|, p_plan through waypoint k at t0 + k dt, straight in between.
#pragma once

#include <cstddef>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "fleet_api/plan_path.hpp"
#include "fleet_api/robot_messages.hpp"
#include "sim_fleet/error_quantiles.hpp"
#include "sim_fleet/fleet_config.hpp"
#include "sim_fleet/simulated_robot.hpp"

namespace lf::sim {

struct TrackingStats {
  std::size_t samples = 0;
  double sum_squares = 0;  // m^2
  double max = 0;          // m
  double rms() const;      // 0 without samples
  void add(double error);
};

// One robot: the newest plan (by plan_id) and its error samples. The error is 3-D for
// multirotors and in x, y for ground robots. A sample counts while the plan runs and for
// `settle` after its last waypoint is due: [t0, t0 + (n - 1) dt + settle].
struct RobotTracking {
  std::string id;
  fleet::RobotKind kind = fleet::RobotKind::multirotor;
  std::uint64_t plan_id = 0;  // 0: no plan seen
  std::optional<fleet::PlanPath> path;
  std::optional<fleet::TimeNs> window_start;  // the first plan's t0
  TrackingStats stats;
  double last_error = 0;  // m, at the latest observation (also after the window)
};

// One point of the fleet-wide error over time: RMS and max over the robots inside their window.
struct TrackingSample {
  fleet::TimeNs t = 0;
  double rms = 0;
  double max = 0;
};

class TrackingMonitor {
 public:
  // `series_period`: how often a TrackingSample is kept (the statistics use every observation).
  TrackingMonitor(const FleetConfig& config, double settle_s, fleet::TimeNs series_period);

  // Takes a plan newer than the robot's current one; false for other robots and older plans.
  bool on_plan(const fleet::PlanMessage& plan);
  // The true states at `now` (FleetSimulator::true_states(), in fleet order).
  void observe(fleet::TimeNs now, const std::vector<TrueState>& states);

  bool every_robot_has_plan() const;
  // When the last waypoint of the latest-ending plan is due; empty until every robot has a plan.
  std::optional<fleet::TimeNs> plans_end() const;
  const std::vector<RobotTracking>& robots() const { return robots_; }
  TrackingStats overall() const;
  // Every sample of every robot, for the fleet's percentiles.
  const ErrorQuantiles& quantiles() const { return quantiles_; }
  const std::vector<TrackingSample>& series() const { return series_; }
  double settle_s() const { return fleet::seconds(settle_); }

  // {"definition", "settle_s", "samples", "rms_m", "max_m", "p50_m", "p95_m", "p99_m" (fleet-wide
  // percentiles of the samples, within 0.5%), "robots": [{"id", "plan_id",
  // "samples", "rms_m", "max_m", "final_error_m"}], "series": {"period_ms", "t_s" (since the
  // start of the run), "rms_m", "max_m"}}.
  nlohmann::json to_json() const;

 private:
  bool in_window(const RobotTracking& robot, fleet::TimeNs now) const;

  std::vector<RobotTracking> robots_;
  fleet::TimeNs start_;
  fleet::TimeNs settle_;
  fleet::TimeNs series_period_;
  std::optional<fleet::TimeNs> next_series_;
  std::vector<TrackingSample> series_;
  ErrorQuantiles quantiles_;
};

}  // namespace lf::sim
