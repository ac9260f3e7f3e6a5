// A typed reader of one fleet topic: takes IDL C samples and converts them to in-process messages.
// Reader<Message> owns its topic, reader, condition and waitset; not for concurrent use.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "fleet_api/endpoints.hpp"
#include "fleet_api/loaned_samples.hpp"
#include "fleet_api/matching.hpp"
#include "fleet_api/participant.hpp"
#include "fleet_api/topic_traits.hpp"
#include "fleet_api/wait_set.hpp"
#include "fleet_api/wire_conversions.hpp"

namespace lf::dds {

template <class Message>
class Reader {
  using Traits = TopicTraits<Message>;
  using Wire = typename Traits::Wire;
  static constexpr std::size_t kTakeBatch = 64;

 public:
  explicit Reader(const Participant& participant)
      : topic_(create_topic(participant, Traits::descriptor(), Traits::name, Traits::qos())),
        reader_(create_reader(participant, topic_, Traits::qos())),
        any_sample_(create_any_sample_condition(reader_)),
        data_waitset_(participant.get()) {
    data_waitset_.attach(any_sample_.get());
  }

  // Removes every waiting sample (with keep-last 1: at most the newest per key) and returns
  // them converted. Samples that fail validation are dropped; take_rejections() says why.
  std::vector<Message> take() {
    std::vector<Message> messages;
    for (;;) {
      const LoanedSamples batch(reader_.get(), kTakeBatch);
      for (std::size_t i = 0; i < batch.size(); ++i) accept(batch.data(i), messages);
      if (batch.size() < kTakeBatch) return messages;
    }
  }

  // The InvalidMessage texts of the samples take() dropped since the last call.
  std::vector<std::string> take_rejections() { return std::exchange(rejections_, {}); }

  // Blocks until samples wait to be taken or `timeout` passes; true when they do.
  bool wait_for_data(std::chrono::nanoseconds timeout) const { return data_waitset_.wait(timeout); }

  bool wait_for_writers(std::size_t count, std::chrono::nanoseconds timeout) const {
    return dds::wait_for_writers(reader_.get(), count, timeout);
  }

  dds_entity_t get() const { return reader_.get(); }

 private:
  void accept(const void* data, std::vector<Message>& messages) {
    if (data == nullptr) return;  // a disposed or unregistered instance (robot, server): no data
    try {
      messages.push_back(from_wire(*static_cast<const Wire*>(data)));
    } catch (const InvalidMessage& rejected) {
      rejections_.emplace_back(rejected.what());
    }
  }

  // Declared in creation order, so deleted children first.
  Entity topic_;
  Entity reader_;
  Entity any_sample_;
  WaitSet data_waitset_;
  std::vector<std::string> rejections_;
};

using PlanReader = Reader<fleet::PlanMessage>;
using RobotStateReader = Reader<fleet::RobotState>;
using PoseReader = Reader<fleet::Pose>;
using CommandReader = Reader<fleet::Command>;
using HeartbeatReader = Reader<fleet::ServerHeartbeat>;

}  // namespace lf::dds
