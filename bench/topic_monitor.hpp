// What the fleet's DDS topics carry, counted by one more participant on the network: each
// sample's serialized size (CDR as the writer serialized it, with its 4-byte encapsulation header,
// before RTPS headers), per topic, and each plan's waypoints against its size. The benchmark across
// hosts runs it on a host of its own (bench/README.md, "Across hosts").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fleet_api/domain_config.hpp"

namespace lf::bench {

struct TopicCount {
  std::string topic;  // lf/plan, lf/robot_state, lf/pose, lf/command, lf/heartbeat
  long long samples = 0;
  long long bytes = 0;
};

struct PlanSize {
  int waypoints = 0;
  long long bytes = 0;
};

struct TopicTraffic {
  double seconds = 0;  // how long it counted
  std::vector<TopicCount> topics;
  std::vector<PlanSize> plans;  // every plan sample, in arrival order
};

// Joins the domain of `config` and counts every sample that reaches it for `seconds`. Its readers
// are best-effort and keep every sample, so they match every writer's QoS and miss none between
// two takes. Throws std::runtime_error when the participant cannot be made.
TopicTraffic count_topic_traffic(const dds::DomainConfig& config, double seconds);

nlohmann::json to_json(const TopicTraffic& traffic);
TopicTraffic topic_traffic_from_json(const nlohmann::json& json);

}  // namespace lf::bench
