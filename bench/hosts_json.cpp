// A run across hosts as JSON and back, so that the report can be drawn again from the file.
#include "bench/hosts_run.hpp"

namespace lf::bench {

nlohmann::json to_json(const HostsRunResult& result) {
  nlohmann::json hosts = nlohmann::json::array(), cpu = nlohmann::json::array();
  for (const HostTraffic& host : result.hosts)
    hosts.push_back({{"host", host.host},
                     {"tx_bytes_per_s", host.tx_bytes},
                     {"rx_bytes_per_s", host.rx_bytes},
                     {"tx_packets_per_s", host.tx_packets},
                     {"rx_packets_per_s", host.rx_packets}});
  for (const ProcessCpu& process : result.cpu)
    cpu.push_back({{"process", process.process}, {"percent", process.percent}});
  return {{"robots", result.robots},
          {"agent_hosts", result.agent_hosts},
          {"seed", result.seed},
          {"error", result.error},
          {"discovery_s", result.discovery_s},
          {"window_s", result.window_s},
          {"replans", result.replans},
          {"deadline_misses", result.deadline_misses},
          {"recorded", result.recorded},
          {"solved", result.solved},
          {"solve_p50_ms", result.solve_p50_ms},
          {"solve_p99_ms", result.solve_p99_ms},
          {"goals_reached", result.goals_reached},
          {"state_age_ms", result.state_age_ms},
          {"most_lost_at_once", result.most_lost_at_once},
          {"hosts", hosts},
          {"cpu", cpu},
          {"topics", to_json(result.topics)},
          {"collision_events", result.collision_events}};
}

HostsRunResult hosts_run_from_json(const nlohmann::json& json) {
  HostsRunResult result;
  result.robots = json.at("robots").get<int>();
  result.agent_hosts = json.at("agent_hosts").get<int>();
  result.seed = json.at("seed").get<std::uint64_t>();
  result.error = json.at("error").get<std::string>();
  result.discovery_s = json.at("discovery_s").get<std::vector<double>>();
  result.window_s = json.at("window_s").get<double>();
  result.replans = json.at("replans").get<long long>();
  result.deadline_misses = json.at("deadline_misses").get<long long>();
  result.recorded = json.value("recorded", 0LL);
  result.solved = json.value("solved", 0LL);
  result.solve_p50_ms = json.at("solve_p50_ms").get<double>();
  result.solve_p99_ms = json.at("solve_p99_ms").get<double>();
  result.goals_reached = json.at("goals_reached").get<long long>();
  result.state_age_ms = json.at("state_age_ms").get<std::vector<double>>();
  result.most_lost_at_once = json.at("most_lost_at_once").get<int>();
  for (const auto& host : json.at("hosts"))
    result.hosts.push_back(
        {host.at("host").get<std::string>(), host.at("tx_bytes_per_s").get<double>(),
         host.at("rx_bytes_per_s").get<double>(), host.at("tx_packets_per_s").get<double>(),
         host.at("rx_packets_per_s").get<double>()});
  for (const auto& process : json.at("cpu"))
    result.cpu.push_back(
        {process.at("process").get<std::string>(), process.at("percent").get<double>()});
  result.topics = topic_traffic_from_json(json.at("topics"));
  result.collision_events = json.at("collision_events").get<long long>();
  return result;
}

}  // namespace lf::bench
