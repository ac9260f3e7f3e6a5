// Errors from Cyclone DDS calls: every failing call becomes a std::runtime_error.
// check() for calls that return a dds_return_t, checked_entity() for calls that create an entity.
#pragma once

#include <dds/dds.h>

#include <string_view>

namespace lf::dds {

// Throws std::runtime_error("<action>: <dds_strretcode text>") when result is negative.
void check(dds_return_t result, std::string_view action);

// Returns the entity, or throws like check() when the creating call failed.
dds_entity_t checked_entity(dds_entity_t result, std::string_view action);

}  // namespace lf::dds
