// What the fleet's DDS topics carry, counted by one more participant (see the header).
#include "bench/topic_monitor.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_serdata.h>

#include <array>
#include <chrono>
#include <thread>

#include "fleet_api/entity.hpp"
#include "fleet_api/participant.hpp"
#include "fleet_api/topic_traits.hpp"

namespace lf::bench {
namespace {

using Clock = std::chrono::steady_clock;

// One topic's reader and its count.
struct CountedReader {
  dds::Entity topic;
  dds::Entity reader;
  TopicCount count;
  bool is_plan = false;
};

template <class Message>
CountedReader counted_reader(const dds::Participant& participant) {
  using Traits = dds::TopicTraits<Message>;
  CountedReader counted;
  counted.topic = dds::Entity(
      dds_create_topic(participant.get(), &Traits::descriptor(), Traits::name, nullptr, nullptr),
      Traits::name);
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(qos, DDS_HISTORY_KEEP_ALL, 0);
  counted.reader = dds::Entity(
      dds_create_reader(participant.get(), counted.topic.get(), qos, nullptr), Traits::name);
  dds_delete_qos(qos);
  counted.count.topic = Traits::name;
  return counted;
}

int plan_waypoints(const ddsi_serdata* data) {
  lf_dds_Plan plan{};
  if (!ddsi_serdata_to_sample(data, &plan, nullptr, nullptr)) return -1;
  const int waypoints = static_cast<int>(plan.waypoints._length);
  dds_sample_free(&plan, &lf_dds_Plan_desc, DDS_FREE_CONTENTS);
  return waypoints;
}

// Takes what the reader holds, counting valid samples; true when it was full (take again).
bool take_all(CountedReader& counted, std::vector<PlanSize>& plans) {
  constexpr std::uint32_t kBatch = 256;
  std::array<ddsi_serdata*, kBatch> samples{};
  std::array<dds_sample_info_t, kBatch> infos{};
  const dds_return_t taken =
      dds_takecdr(counted.reader.get(), samples.data(), kBatch, infos.data(), DDS_ANY_STATE);
  for (dds_return_t i = 0; i < taken; ++i) {
    if (infos[i].valid_data) {
      const long long bytes = ddsi_serdata_size(samples[i]);
      ++counted.count.samples;
      counted.count.bytes += bytes;
      if (counted.is_plan) plans.push_back({plan_waypoints(samples[i]), bytes});
    }
    ddsi_serdata_unref(samples[i]);
  }
  return taken == static_cast<dds_return_t>(kBatch);
}

}  // namespace

TopicTraffic count_topic_traffic(const dds::DomainConfig& config, double seconds) {
  const dds::Participant participant(config);
  std::vector<CountedReader> readers;
  readers.push_back(counted_reader<fleet::PlanMessage>(participant));
  readers.back().is_plan = true;
  readers.push_back(counted_reader<fleet::RobotState>(participant));
  readers.push_back(counted_reader<fleet::Pose>(participant));
  readers.push_back(counted_reader<fleet::Command>(participant));
  readers.push_back(counted_reader<fleet::ServerHeartbeat>(participant));
  TopicTraffic traffic;
  const auto start = Clock::now();
  const auto end = start + std::chrono::duration<double>(seconds);
  while (Clock::now() < end) {
    for (CountedReader& counted : readers)
      while (take_all(counted, traffic.plans)) {
      }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  traffic.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  for (CountedReader& counted : readers) traffic.topics.push_back(counted.count);
  return traffic;
}

nlohmann::json to_json(const TopicTraffic& traffic) {
  nlohmann::json topics = nlohmann::json::array(), plans = nlohmann::json::array();
  for (const TopicCount& count : traffic.topics)
    topics.push_back({{"topic", count.topic}, {"samples", count.samples}, {"bytes", count.bytes}});
  for (const PlanSize& plan : traffic.plans) plans.push_back({plan.waypoints, plan.bytes});
  return {{"seconds", traffic.seconds}, {"topics", topics}, {"plans", plans}};
}

TopicTraffic topic_traffic_from_json(const nlohmann::json& json) {
  TopicTraffic traffic;
  traffic.seconds = json.at("seconds").get<double>();
  for (const auto& count : json.at("topics"))
    traffic.topics.push_back({count.at("topic").get<std::string>(),
                              count.at("samples").get<long long>(),
                              count.at("bytes").get<long long>()});
  for (const auto& plan : json.at("plans"))
    traffic.plans.push_back({plan.at(0).get<int>(), plan.at(1).get<long long>()});
  return traffic;
}

}  // namespace lf::bench
