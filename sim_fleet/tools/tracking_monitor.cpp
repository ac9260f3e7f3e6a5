#include "sim_fleet/tools/tracking_monitor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace lf::sim {
namespace {

constexpr const char* kDefinition =
    "e(t) = |p_true(t) - p_plan(t)| (x, y for ground robots), p_plan the plan's curve (the "
    "quadratic B-spline of its waypoints, waypoint k due at t0 + k dt), sampled at every "
    "motion-capture tick from t0 to the last waypoint's time + settle_s; rms = sqrt(mean of e^2 "
    "over robots and samples); p50, p95, p99: nearest-rank percentiles of all samples of all "
    "robots (log histogram, within 0.5%)";

double rounded(double value) {
  return std::round(value * 1e6) / 1e6;
}

}  // namespace

double TrackingStats::rms() const {
  return samples == 0 ? 0.0 : std::sqrt(sum_squares / static_cast<double>(samples));
}

void TrackingStats::add(double error) {
  ++samples;
  sum_squares += error * error;
  max = std::max(max, error);
}

TrackingMonitor::TrackingMonitor(const FleetConfig& config, double settle_s,
                                 fleet::TimeNs series_period)
    : start_(config.start_time),
      settle_(fleet::nanoseconds(settle_s)),
      series_period_(series_period) {
  for (const RobotSpec& spec : config.robots) {
    RobotTracking robot;
    robot.id = spec.id;
    robot.kind = spec.kind;
    robots_.push_back(std::move(robot));
  }
}

bool TrackingMonitor::on_plan(const fleet::PlanMessage& plan) {
  const auto robot = std::find_if(robots_.begin(), robots_.end(),
                                  [&](const RobotTracking& r) { return r.id == plan.robot; });
  if (robot == robots_.end() || plan.plan_id <= robot->plan_id || plan.waypoints.empty() ||
      !(plan.dt > 0)) {
    return false;
  }
  robot->plan_id = plan.plan_id;
  robot->path.emplace(plan);
  if (!robot->window_start) robot->window_start = plan.t0;
  return true;
}

bool TrackingMonitor::in_window(const RobotTracking& robot, fleet::TimeNs now) const {
  return robot.path && now >= *robot.window_start && now <= robot.path->end_time() + settle_;
}

void TrackingMonitor::observe(fleet::TimeNs now, const std::vector<TrueState>& states) {
  TrackingStats tick;
  for (std::size_t i = 0; i < robots_.size() && i < states.size(); ++i) {
    RobotTracking& robot = robots_[i];
    if (!robot.path || now < *robot.window_start) continue;
    Eigen::Vector3d error = states[i].position - robot.path->position_at(now);
    if (robot.kind == fleet::RobotKind::ground) error.z() = 0;
    robot.last_error = error.norm();
    if (!in_window(robot, now)) continue;
    robot.stats.add(error.norm());
    tick.add(error.norm());
    quantiles_.add(error.norm());
  }
  if (tick.samples == 0 || (next_series_ && now < *next_series_)) return;
  next_series_ = now + series_period_;
  series_.push_back({now, tick.rms(), tick.max});
}

bool TrackingMonitor::every_robot_has_plan() const {
  return std::all_of(robots_.begin(), robots_.end(),
                     [](const RobotTracking& robot) { return robot.path.has_value(); });
}

std::optional<fleet::TimeNs> TrackingMonitor::plans_end() const {
  if (!every_robot_has_plan()) return std::nullopt;
  fleet::TimeNs end = std::numeric_limits<fleet::TimeNs>::min();
  for (const RobotTracking& robot : robots_) end = std::max(end, robot.path->end_time());
  return end;
}

TrackingStats TrackingMonitor::overall() const {
  TrackingStats total;
  for (const RobotTracking& robot : robots_) {
    total.samples += robot.stats.samples;
    total.sum_squares += robot.stats.sum_squares;
    total.max = std::max(total.max, robot.stats.max);
  }
  return total;
}

nlohmann::json TrackingMonitor::to_json() const {
  const TrackingStats total = overall();
  nlohmann::json robots = nlohmann::json::array();
  for (const RobotTracking& robot : robots_) {
    robots.push_back({{"id", robot.id},
                      {"plan_id", robot.plan_id},
                      {"samples", robot.stats.samples},
                      {"rms_m", rounded(robot.stats.rms())},
                      {"max_m", rounded(robot.stats.max)},
                      {"final_error_m", rounded(robot.last_error)}});
  }
  nlohmann::json t = nlohmann::json::array(), rms = nlohmann::json::array(),
                 max = nlohmann::json::array(), cdf = nlohmann::json::array();
  // The distribution as [share, error] pairs, for plots of it (bench/run_navigation_bench.sh).
  for (int percent = 5; percent <= 95; percent += 5)
    cdf.push_back({percent / 100.0, rounded(quantiles_.quantile(percent / 100.0))});
  cdf.push_back({0.99, rounded(quantiles_.quantile(0.99))});
  for (const TrackingSample& sample : series_) {
    t.push_back(rounded(fleet::seconds(sample.t - start_)));
    rms.push_back(rounded(sample.rms));
    max.push_back(rounded(sample.max));
  }
  return {{"definition", kDefinition},
          {"settle_s", settle_s()},
          {"samples", total.samples},
          {"rms_m", rounded(total.rms())},
          {"max_m", rounded(total.max)},
          {"p50_m", rounded(quantiles_.quantile(0.5))},
          {"p95_m", rounded(quantiles_.quantile(0.95))},
          {"p99_m", rounded(quantiles_.quantile(0.99))},
          {"quantiles_m", cdf},
          {"robots", robots},
          {"series",
           {{"period_ms", fleet::seconds(series_period_) * 1e3},
            {"t_s", t},
            {"rms_m", rms},
            {"max_m", max}}}};
}

}  // namespace lf::sim
