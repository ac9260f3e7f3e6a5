#include "fleet_api/topic_qos.hpp"

#include <dds/dds.h>

namespace lf::dds {
namespace {

// How long a reliable write may block on a full history before it fails with a timeout.
constexpr dds_duration_t kReliableMaxBlocking = DDS_MSECS(100);

Qos keep_last_one(dds_reliability_kind_t reliability, dds_durability_kind_t durability) {
  Qos qos;
  dds_qset_reliability(qos.get(), reliability, kReliableMaxBlocking);
  dds_qset_durability(qos.get(), durability);
  dds_qset_history(qos.get(), DDS_HISTORY_KEEP_LAST, 1);
  return qos;
}

}  // namespace

Qos plan_qos() {
  return keep_last_one(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_TRANSIENT_LOCAL);
}

Qos robot_state_qos() {
  return keep_last_one(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE);
}

Qos pose_qos() {
  return keep_last_one(DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE);
}

Qos command_qos() {
  return keep_last_one(DDS_RELIABILITY_BEST_EFFORT, DDS_DURABILITY_VOLATILE);
}

Qos heartbeat_qos() {
  return keep_last_one(DDS_RELIABILITY_RELIABLE, DDS_DURABILITY_VOLATILE);
}

}  // namespace lf::dds
