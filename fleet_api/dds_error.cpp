#include "fleet_api/dds_error.hpp"

#include <stdexcept>
#include <string>

namespace lf::dds {

void check(dds_return_t result, std::string_view action) {
  if (result >= 0) return;
  throw std::runtime_error("lf::dds: " + std::string(action) + ": " + dds_strretcode(result));
}

dds_entity_t checked_entity(dds_entity_t result, std::string_view action) {
  check(result, action);
  return result;
}

}  // namespace lf::dds
