// The QoS of each fleet topic, shared by its topic, writers and readers (README.md says why).
// Every topic keeps the last sample per key (robot, or server for the heartbeat); they differ in
// reliability and durability.
#pragma once

#include "fleet_api/qos.hpp"

namespace lf::dds {

// Reliable, transient-local, keep-last 1: a late-joining agent still gets its current plan.
Qos plan_qos();
// Reliable, volatile, keep-last 1: the newest state per robot arrives despite a lost packet.
Qos robot_state_qos();
// Best-effort, volatile, keep-last 1: a lost pose is superseded by the next one.
Qos pose_qos();
// Best-effort, volatile, keep-last 1: a late command is worse than none; the next one follows.
Qos command_qos();
// Reliable, volatile, keep-last 1: a lost heartbeat is repaired by the newest, never by a queue of
// stale obstacle lists.
Qos heartbeat_qos();

}  // namespace lf::dds
