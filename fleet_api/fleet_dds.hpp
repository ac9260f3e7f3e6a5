// The fleet's DDS interface in one include: participants, typed writers and readers.
// Topics, QoS and the time base are described in fleet_api/README.md.
#pragma once

#include "fleet_api/domain_config.hpp"
#include "fleet_api/participant.hpp"
#include "fleet_api/reader.hpp"
#include "fleet_api/wire_validation.hpp"
#include "fleet_api/writer.hpp"
