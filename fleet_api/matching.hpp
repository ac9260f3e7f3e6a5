// Blocking waits on the remote side of a writer or reader: matched endpoints, acknowledgements.
// Each wait sleeps on a waitset (no spinning) and reports a timeout by returning false.
#pragma once

#include <dds/dds.h>

#include <chrono>
#include <cstddef>

namespace lf::dds {

// The writer or reader must have been made by endpoints.hpp (its matched status enabled).
bool wait_for_readers(dds_entity_t writer, std::size_t count, std::chrono::nanoseconds timeout);
bool wait_for_writers(dds_entity_t reader, std::size_t count, std::chrono::nanoseconds timeout);

// Until every matched reliable reader acknowledged every sample the writer wrote so far. Readers
// that have not answered a heartbeat yet are not waited for (Cyclone's behaviour).
bool wait_for_acknowledgements(dds_entity_t writer, std::chrono::nanoseconds timeout);

}  // namespace lf::dds
