// Ownership of a Cyclone DDS QoS object (dds_qos_t).
// Qos creates it on construction and deletes it on destruction; policies are set through get().
#pragma once

#include <dds/dds.h>

#include <memory>

namespace lf::dds {

class Qos {
 public:
  Qos();  // throws std::runtime_error when Cyclone cannot allocate one

  dds_qos_t* get() const { return qos_.get(); }

 private:
  struct Deleter {
    void operator()(dds_qos_t* qos) const { dds_delete_qos(qos); }
  };
  std::unique_ptr<dds_qos_t, Deleter> qos_;
};

}  // namespace lf::dds
