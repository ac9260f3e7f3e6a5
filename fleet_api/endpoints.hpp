// Creation of the topics, writers, readers and read conditions of the fleet topics.
// Writers and readers come with only their matched status enabled, for matching.hpp's waits.
#pragma once

#include <dds/dds.h>

#include "fleet_api/entity.hpp"
#include "fleet_api/participant.hpp"
#include "fleet_api/qos.hpp"

namespace lf::dds {

Entity create_topic(const Participant& participant, const dds_topic_descriptor_t& descriptor,
                    const char* name, const Qos& qos);
Entity create_writer(const Participant& participant, const Entity& topic, const Qos& qos);
Entity create_reader(const Participant& participant, const Entity& topic, const Qos& qos);
// Triggers while the reader holds any sample, read or not.
Entity create_any_sample_condition(const Entity& reader);

}  // namespace lf::dds
