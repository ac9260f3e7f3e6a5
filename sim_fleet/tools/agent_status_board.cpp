#include "sim_fleet/tools/agent_status_board.hpp"

#include <algorithm>
#include <cmath>

namespace lf::sim {

AgentStatusBoard::AgentStatusBoard(const FleetConfig& config) : start_(config.start_time) {
  for (const RobotSpec& spec : config.robots) {
    AgentReport report;
    report.robot = spec.id;
    reports_.push_back(std::move(report));
  }
}

void AgentStatusBoard::on_states(const std::vector<fleet::RobotState>& states) {
  for (const fleet::RobotState& state : states) {
    const auto report = std::find_if(reports_.begin(), reports_.end(),
                                     [&](const AgentReport& r) { return r.robot == state.robot; });
    if (report == reports_.end()) continue;
    ++report->states;
    if (report->states > 1 && state.stamp < report->stamp) continue;
    if (report->states > 1 && state.status == fleet::AgentStatus::failsafe &&
        report->status != fleet::AgentStatus::failsafe) {
      report->failsafe_onsets.push_back(state.stamp);
    }
    report->stamp = state.stamp;
    report->status = state.status;
    report->plan_id = state.plan_id;
    report->tracking_error = state.tracking_error;
  }
}

bool AgentStatusBoard::follows(const std::string& robot, std::uint64_t plan_id) const {
  const auto report = std::find_if(reports_.begin(), reports_.end(),
                                   [&](const AgentReport& r) { return r.robot == robot; });
  return report != reports_.end() && report->states > 0 && report->plan_id >= plan_id;
}

nlohmann::json AgentStatusBoard::to_json() const {
  nlohmann::json agents = nlohmann::json::array();
  for (const AgentReport& report : reports_) {
    nlohmann::json onsets = nlohmann::json::array();
    for (const fleet::TimeNs onset : report.failsafe_onsets) {
      onsets.push_back(std::round(fleet::seconds(onset - start_) * 1e6) / 1e6);
    }
    agents.push_back({{"id", report.robot},
                      {"states", report.states},
                      {"status", report.states > 0 ? fleet::to_string(report.status) : "unheard"},
                      {"plan_id", report.plan_id},
                      {"tracking_error_m", std::round(report.tracking_error * 1e6) / 1e6},
                      {"failsafe_onsets_s", onsets}});
  }
  return agents;
}

}  // namespace lf::sim
