// The fleet clock in real time: nanoseconds since the unix epoch (CLOCK_REALTIME), the time base
// of every stamp on the wire outside lock-step simulation (fleet_api/README.md, "Time base").
#pragma once

#include "fleet_api/robot_messages.hpp"

namespace lf::control {

fleet::TimeNs fleet_clock_now();

}  // namespace lf::control
