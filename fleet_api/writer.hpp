// A typed writer of one fleet topic: converts in-process messages to IDL C samples and sends them.
// Writer<Message> owns its topic and writer entities; it must not outlive its Participant.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstddef>
#include <string>

#include "fleet_api/dds_error.hpp"
#include "fleet_api/endpoints.hpp"
#include "fleet_api/matching.hpp"
#include "fleet_api/participant.hpp"
#include "fleet_api/topic_traits.hpp"
#include "fleet_api/wire_conversions.hpp"

namespace lf::dds {

template <class Message>
class Writer {
  using Traits = TopicTraits<Message>;

 public:
  explicit Writer(const Participant& participant)
      : topic_(create_topic(participant, Traits::descriptor(), Traits::name, Traits::qos())),
        writer_(create_writer(participant, topic_, Traits::qos())) {}

  // Throws InvalidMessage (and sends nothing) for an invalid message, std::runtime_error when
  // Cyclone fails (e.g. a reliable write blocked past its max blocking time).
  void write(const Message& message) {
    const auto wire = to_wire(message);
    const dds_return_t result = dds_write(writer_.get(), sample_pointer(wire));
    if (result < 0) check(result, std::string("write ") + Traits::name);
  }

  // Sends what write batching held back (DomainConfig::write_batching); without it, nothing waits.
  void flush() const { dds_write_flush(writer_.get()); }

  // Samples written before a reader matched are lost to it unless the topic is transient-local.
  bool wait_for_readers(std::size_t count, std::chrono::nanoseconds timeout) const {
    return dds::wait_for_readers(writer_.get(), count, timeout);
  }

  // Reliable topics: true once every matched reader acknowledged everything written. A reader
  // that has not answered a heartbeat yet does not count: no proof of delivery to a new reader.
  bool wait_for_acknowledgements(std::chrono::nanoseconds timeout) const {
    return dds::wait_for_acknowledgements(writer_.get(), timeout);
  }

  dds_entity_t get() const { return writer_.get(); }

 private:
  Entity topic_;  // declared first: deleted after the writer
  Entity writer_;
};

using PlanWriter = Writer<fleet::PlanMessage>;
using RobotStateWriter = Writer<fleet::RobotState>;
using PoseWriter = Writer<fleet::Pose>;
using CommandWriter = Writer<fleet::Command>;
using HeartbeatWriter = Writer<fleet::ServerHeartbeat>;

}  // namespace lf::dds
