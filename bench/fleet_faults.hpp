// The faults lf-bench-fleet has lf-sim inject: people faster than the default walk, motion-capture
// latency, robots losing motion capture for a while and single pose samples lost. Their flags,
// the lf-sim arguments they become, and how the report records and names them.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/command_line.hpp"
#include "planner/instance.hpp"

namespace lf::bench {

// lf-sim --lose-tracking ROBOT:FROM_S[:UNTIL_S]: the times are lf-sim's, seconds since it
// started, which is before lf-bench-fleet's measuring window opens (report.json's
// sim_started_before_window_s says by how much).
struct TrackingLoss {
  std::string text;  // as given, passed on to lf-sim unchanged
  std::string robot;
  double from_s = 0;
  std::optional<double> until_s;  // none: for the rest of the run
};

struct SimFaults {
  std::optional<double> pedestrian_speed;  // m/s; none: lf-sim's default walk (0.8)
  std::optional<double> pose_latency_ms;   // lf-sim --latency-ms; none: its default (10)
  std::vector<TrackingLoss> lose_tracking;
  double pose_loss = 0;  // lf-sim --pose-loss: share of pose samples dropped, in [0, 1)

  bool any() const {
    return pedestrian_speed || pose_latency_ms || !lose_tracking.empty() || pose_loss > 0;
  }
};

// --pedestrian-speed, --pose-latency-ms, --lose-tracking (repeatable) and --pose-loss; a bad
// value throws base::UsageError naming the flag.
void add_sim_fault_flags(base::CommandLine& cli, SimFaults& faults);

// Throws base::UsageError naming the flag: --pedestrian-speed without pedestrians, a
// --lose-tracking robot the fleet does not have.
void check_sim_faults(const SimFaults& faults, int pedestrians);
void check_sim_fault_robots(const SimFaults& faults, const planner::Instance& fleet);

// The lf-sim flags that inject them (nothing for a fault not asked for: lf-sim's defaults).
std::vector<std::string> sim_fault_arguments(const SimFaults& faults);

// report.json's config.sim_faults: the faults as asked for (null: lf-sim's default).
nlohmann::ordered_json sim_faults_json(const SimFaults& faults);
// The table's "faults" cell from config.sim_faults: "people 1.5 m/s, cf05 lost 60-62 s", "-" for
// none (and for reports from before the faults).
std::string sim_faults_text(const nlohmann::json& sim_faults);

}  // namespace lf::bench
