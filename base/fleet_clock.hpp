// The fleet clock in real time: nanoseconds since the unix epoch (CLOCK_REALTIME), the time base
// of every stamp on the wire outside lock-step simulation (fleet_api/README.md, "Time base").
#pragma once

#include "base/fleet_time.hpp"

namespace lf::base {

TimeNs fleet_clock_now();

}  // namespace lf::base
