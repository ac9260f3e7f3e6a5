#include "fleet_api/endpoints.hpp"

#include <string>

#include "fleet_api/dds_error.hpp"

namespace lf::dds {

Entity create_topic(const Participant& participant, const dds_topic_descriptor_t& descriptor,
                    const char* name, const Qos& qos) {
  return Entity(dds_create_topic(participant.get(), &descriptor, name, qos.get(), nullptr),
                "create topic " + std::string(name));
}

Entity create_writer(const Participant& participant, const Entity& topic, const Qos& qos) {
  Entity writer(dds_create_writer(participant.get(), topic.get(), qos.get(), nullptr),
                "create writer");
  check(dds_set_status_mask(writer.get(), DDS_PUBLICATION_MATCHED_STATUS),
        "set writer status mask");
  return writer;
}

Entity create_reader(const Participant& participant, const Entity& topic, const Qos& qos) {
  Entity reader(dds_create_reader(participant.get(), topic.get(), qos.get(), nullptr),
                "create reader");
  check(dds_set_status_mask(reader.get(), DDS_SUBSCRIPTION_MATCHED_STATUS),
        "set reader status mask");
  return reader;
}

Entity create_any_sample_condition(const Entity& reader) {
  return Entity(dds_create_readcondition(reader.get(), DDS_ANY_STATE), "create read condition");
}

}  // namespace lf::dds
