#include "fleet_api/qos.hpp"

#include <stdexcept>

namespace lf::dds {

Qos::Qos() : qos_(dds_create_qos()) {
  if (!qos_) throw std::runtime_error("lf::dds: create qos: out of memory");
}

}  // namespace lf::dds
