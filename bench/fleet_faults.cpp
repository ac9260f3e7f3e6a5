#include "bench/fleet_faults.hpp"

#include <algorithm>
#include <charconv>
#include <system_error>

#include "bench/markdown_table.hpp"

namespace lf::bench {
namespace {

using nlohmann::json;
using nlohmann::ordered_json;

constexpr double kMaxSeconds = 1e6;  // as lf-sim takes them

// The shortest text that reads back as the same double, so lf-sim gets exactly the value given.
std::string round_trip(double value) {
  char buffer[32];
  const auto [end, error] = std::to_chars(buffer, buffer + sizeof buffer, value);
  return error == std::errc() ? std::string(buffer, end) : std::to_string(value);
}

double seconds_part(const base::FlagValue& v, const std::string& part) {
  const double seconds = base::FlagValue{v.flag, part}.non_negative();
  if (seconds > kMaxSeconds) v.fail(std::string("at most 1e6 s, got '").append(part).append("'"));
  return seconds;
}

TrackingLoss parse_tracking_loss(const base::FlagValue& v) {
  const std::string& text = v.text;
  const auto first = text.find(':');
  const auto second = first == std::string::npos ? first : text.find(':', first + 1);
  if (first == std::string::npos || first == 0 ||
      (second != std::string::npos && text.find(':', second + 1) != std::string::npos)) {
    v.fail(std::string("expected ROBOT:FROM_S[:UNTIL_S], got '").append(text).append("'"));
  }
  TrackingLoss loss{text, text.substr(0, first), 0, std::nullopt};
  loss.from_s = seconds_part(v, text.substr(first + 1, second - first - 1));
  if (second != std::string::npos) {
    loss.until_s = seconds_part(v, text.substr(second + 1));
    if (*loss.until_s <= loss.from_s)
      v.fail(std::string("UNTIL_S must be after FROM_S in '").append(text).append("'"));
  }
  return loss;
}

}  // namespace

void add_sim_fault_flags(base::CommandLine& cli, SimFaults& faults) {
  cli.value("--pedestrian-speed", [&](const base::FlagValue& v) {
    faults.pedestrian_speed = v.non_negative();
    if (*faults.pedestrian_speed > 10)
      v.fail(std::string("expected 0 to 10 m/s, got '").append(v.text).append("'"));
  });
  cli.value("--pose-latency-ms", [&](const base::FlagValue& v) {
    faults.pose_latency_ms = v.non_negative();
    if (*faults.pose_latency_ms > 10'000)
      v.fail(std::string("expected 0 to 10000 ms, got '").append(v.text).append("'"));
  });
  cli.value("--lose-tracking", [&](const base::FlagValue& v) {
    faults.lose_tracking.push_back(parse_tracking_loss(v));
  });
  cli.value("--pose-loss", [&](const base::FlagValue& v) {
    faults.pose_loss = v.number();
    if (!(faults.pose_loss >= 0 && faults.pose_loss < 1))
      v.fail(
          std::string("expected a fraction from 0 to below 1, got '").append(v.text).append("'"));
  });
}

void check_sim_faults(const SimFaults& faults, int pedestrians) {
  if (faults.pedestrian_speed && pedestrians == 0)
    throw base::UsageError("--pedestrian-speed: only with --pedestrians 1 or more");
}

void check_sim_fault_robots(const SimFaults& faults, const planner::Instance& fleet) {
  for (const TrackingLoss& loss : faults.lose_tracking) {
    const auto& agents = fleet.agents;
    if (std::none_of(agents.begin(), agents.end(),
                     [&](const planner::AgentTask& agent) { return agent.id == loss.robot; }))
      throw base::UsageError(std::string("--lose-tracking: robot '")
                                 .append(loss.robot)
                                 .append("' is not in the fleet"));
  }
}

std::vector<std::string> sim_fault_arguments(const SimFaults& faults) {
  std::vector<std::string> arguments;
  if (faults.pedestrian_speed)
    arguments.insert(arguments.end(), {"--pedestrian-speed", round_trip(*faults.pedestrian_speed)});
  if (faults.pose_latency_ms)
    arguments.insert(arguments.end(), {"--latency-ms", round_trip(*faults.pose_latency_ms)});
  for (const TrackingLoss& loss : faults.lose_tracking)
    arguments.insert(arguments.end(), {"--lose-tracking", loss.text});
  if (faults.pose_loss > 0)
    arguments.insert(arguments.end(), {"--pose-loss", round_trip(faults.pose_loss)});
  return arguments;
}

ordered_json sim_faults_json(const SimFaults& faults) {
  ordered_json losses = ordered_json::array();
  for (const TrackingLoss& loss : faults.lose_tracking)
    losses.push_back({{"robot", loss.robot},
                      {"from_s", loss.from_s},
                      {"until_s", loss.until_s ? ordered_json(*loss.until_s) : ordered_json()}});
  const auto or_null = [](const std::optional<double>& value) {
    return value ? ordered_json(*value) : ordered_json();
  };
  return {{"pedestrian_speed_mps", or_null(faults.pedestrian_speed)},
          {"pose_latency_ms", or_null(faults.pose_latency_ms)},
          {"lose_tracking", losses},
          {"lose_tracking_times", "seconds since lf-sim started"},
          {"pose_loss", faults.pose_loss}};
}

std::string sim_faults_text(const json& sim_faults) {
  if (!sim_faults.is_object()) return "-";
  std::vector<std::string> parts;
  if (const json speed = sim_faults.value("pedestrian_speed_mps", json()); speed.is_number())
    parts.push_back("people " + shortest_number(speed.get<double>()) + " m/s");
  if (const json latency = sim_faults.value("pose_latency_ms", json()); latency.is_number())
    parts.push_back("pose latency " + shortest_number(latency.get<double>()) + " ms");
  for (const json& loss : sim_faults.value("lose_tracking", json::array())) {
    const std::string from = shortest_number(loss.value("from_s", 0.0));
    const json until = loss.value("until_s", json());
    parts.push_back(loss.value("robot", "?") + " lost " +
                    (until.is_number() ? from + "-" + shortest_number(until.get<double>()) + " s"
                                       : "from " + from + " s"));
  }
  if (const double loss = sim_faults.value("pose_loss", 0.0); loss > 0)
    parts.push_back(shortest_number(100 * loss) + " % poses lost");
  if (parts.empty()) return "-";
  std::string text = parts.front();
  for (std::size_t i = 1; i < parts.size(); ++i) text.append(", ").append(parts[i]);
  return text;
}

}  // namespace lf::bench
